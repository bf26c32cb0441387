#pragma once
// Runs the reality-gap engine calls off the GUI thread, one at a time: compare a model with a
// data set, diagnose the missing effect, identify parameters. Progress comes back through the
// engine's callbacks (throttled, posted to the GUI thread); Cancel makes them return false.
#include "ident/bench_compare.h"
#include "ident/bench_diagnose.h"
#include "ident/compare.h"
#include "ident/dataset.h"
#include "ident/diagnose.h"
#include "ident/diagnose_loop.h"
#include "ident/identify.h"

#include <QObject>
#include <QThreadPool>

#include <atomic>
#include <memory>

namespace gs::widgets {

using DatasetPtr = std::shared_ptr<const ident::Dataset>;

class RealityGapRunner : public QObject {
    Q_OBJECT
public:
    explicit RealityGapRunner(QObject* parent = nullptr);
    ~RealityGapRunner() override; ///< cancels and waits

    bool isBusy() const { return busy_; }
    int threads() const { return threads_; }
    void setThreads(int threads) { threads_ = threads; }

    bool compare(const sim::SimModel& model, DatasetPtr data);
    /// allChannels: DiagnoseOptions::allChannels (floor candidates judged on every channel).
    bool diagnose(const sim::SimModel& model, DatasetPtr data, bool allChannels = true);
    /// The diagnosis loop (ident::diagnoseLoop): add the winner, re-identify, diagnose again
    /// until `none`. Cancel stops it with the steps completed. Empty candidates: every effect.
    bool diagnoseLoop(const sim::SimModel& model, DatasetPtr data, bool allChannels = true,
                      std::vector<std::string> candidates = {});
    /// Identification with `options` (its progress callback is replaced).
    bool identify(const sim::SimModel& model, DatasetPtr data, ident::IdentifyOptions options);
    /// A bench data set (setup bench) in a bench model: the angle replay and its error.
    bool compareBench(const sim::BenchModel& model, DatasetPtr data);
    /// The diagnosis loop on a bench data set (ident::diagnoseBench); Cancel stops it after the
    /// running fit, with the steps completed.
    bool diagnoseBench(const sim::BenchModel& model, DatasetPtr data);
    void cancel() { cancel_ = true; }

signals:
    void progress(const QString& stage, double fraction);
    /// The best eq. 8 error so far during identification (evaluations, error).
    void errorPoint(int evaluations, double error);
    void compared(std::shared_ptr<const gs::ident::ComparisonResult> result);
    void diagnosed(std::shared_ptr<const gs::ident::DiagnoseResult> result);
    void loopDiagnosed(std::shared_ptr<const gs::ident::DiagnoseLoopResult> result);
    void identified(std::shared_ptr<const gs::ident::IdentifyResult> result);
    void benchCompared(std::shared_ptr<const gs::ident::BenchComparison> result);
    void benchDiagnosed(std::shared_ptr<const gs::ident::BenchDiagnoseResult> result);
    void failed(const QString& message);
    void busyChanged(bool busy);

private:
    template <class Job> bool launch(Job job);
    bool postProgress(const QString& stage, double fraction);

    QThreadPool pool_;
    std::atomic<bool> cancel_{false};
    std::atomic<qint64> lastPost_ms_{0};
    bool busy_ = false;
    int threads_ = 0;
};

} // namespace gs::widgets
