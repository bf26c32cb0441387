#include "widgets/reality_gap/reality_gap_runner.h"

#include <QDateTime>
#include <functional>

namespace gs::widgets {

RealityGapRunner::RealityGapRunner(QObject* parent) : QObject(parent) {
    pool_.setMaxThreadCount(1);
}

RealityGapRunner::~RealityGapRunner() {
    cancel_ = true;
    pool_.waitForDone();
}

bool RealityGapRunner::postProgress(const QString& stage, double fraction) {
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    if (now - lastPost_ms_.load() >= 80 || fraction >= 1.0) { // at most ~12 updates a second
        lastPost_ms_ = now;
        QMetaObject::invokeMethod(this,
                                  [this, stage, fraction] { emit progress(stage, fraction); });
    }
    return !cancel_.load();
}

// A job returns what delivers its result; that runs on the GUI thread once the runner is free,
// so that a slot receiving the result can start the next job at once (it used to be refused
// when the result arrived before the "free" notice).
template <class Job> bool RealityGapRunner::launch(Job job) {
    if (busy_)
        return false;
    busy_ = true;
    cancel_ = false;
    emit busyChanged(true);
    pool_.start([this, job]() mutable {
        QString error;
        std::function<void()> deliver;
        try {
            deliver = job();
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(this, [this, error, deliver] {
            busy_ = false;
            if (!error.isEmpty())
                emit failed(error);
            else if (deliver)
                deliver();
            if (!busy_) // a slot may have started the next job
                emit busyChanged(false);
        });
    });
    return true;
}

bool RealityGapRunner::compare(const sim::SimModel& model, DatasetPtr data) {
    return launch([this, model, data] {
        ident::CompareOptions options;
        options.threads = threads_;
        options.progress = [this](const Progress& p) {
            return postProgress(tr("Comparing"), p.fraction);
        };
        auto result = std::make_shared<const ident::ComparisonResult>(
            ident::compareModel(model, *data, options));
        return std::function<void()>([this, result] { emit compared(result); });
    });
}

bool RealityGapRunner::diagnose(const sim::SimModel& model, DatasetPtr data, bool allChannels) {
    return launch([this, model, data, allChannels] {
        ident::DiagnoseOptions options;
        options.threads = threads_;
        options.allChannels = allChannels;
        options.progress = [this](const Progress& p) {
            return postProgress(QString::fromStdString(p.stage), p.fraction);
        };
        auto result =
            std::make_shared<const ident::DiagnoseResult>(ident::diagnose(model, *data, options));
        return std::function<void()>([this, result] { emit diagnosed(result); });
    });
}

bool RealityGapRunner::diagnoseLoop(const sim::SimModel& model, DatasetPtr data, bool allChannels,
                                    std::vector<std::string> candidates) {
    return launch([this, model, data, allChannels, candidates] {
        ident::DiagnoseLoopOptions options;
        options.diagnose.threads = threads_;
        options.diagnose.allChannels = allChannels;
        options.diagnose.candidates = candidates;
        options.progress = [this](const Progress& p) {
            return postProgress(QString::fromStdString(p.stage), p.fraction);
        };
        auto result = std::make_shared<const ident::DiagnoseLoopResult>(
            ident::diagnoseLoop(model, *data, options));
        return std::function<void()>([this, result] { emit loopDiagnosed(result); });
    });
}

bool RealityGapRunner::identify(const sim::SimModel& model, DatasetPtr data,
                                ident::IdentifyOptions options) {
    return launch([this, model, data, options]() mutable {
        options.threads = threads_;
        options.progress = [this](const Progress& p) {
            const int n = static_cast<int>(p.done);
            const double e = p.best;
            QMetaObject::invokeMethod(this, [this, n, e] { emit errorPoint(n, e); });
            return postProgress(tr("Identifying (%1)").arg(QString::fromStdString(p.stage)),
                                p.fraction);
        };
        auto result =
            std::make_shared<const ident::IdentifyResult>(ident::identify(model, *data, options));
        return std::function<void()>([this, result] { emit identified(result); });
    });
}

bool RealityGapRunner::compareBench(const sim::BenchModel& model, DatasetPtr data) {
    return launch([this, model, data] {
        postProgress(tr("Comparing (bench)"), 0.0);
        auto result = std::make_shared<const ident::BenchComparison>(
            ident::compareBench(model, *data, threads_));
        return std::function<void()>([this, result] { emit benchCompared(result); });
    });
}

bool RealityGapRunner::diagnoseBench(const sim::BenchModel& model, DatasetPtr data) {
    return launch([this, model, data] {
        ident::BenchDiagnoseOptions options;
        options.threads = threads_;
        options.progress = [this](const Progress& p) {
            return postProgress(tr("Diagnosing (bench): %1").arg(QString::fromStdString(p.stage)),
                                p.fraction);
        };
        auto result = std::make_shared<const ident::BenchDiagnoseResult>(
            ident::diagnoseBench(model, *data, options));
        return std::function<void()>([this, result] { emit benchDiagnosed(result); });
    });
}

} // namespace gs::widgets
