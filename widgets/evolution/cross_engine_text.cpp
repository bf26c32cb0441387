#include "widgets/evolution/cross_engine_text.h"

#include "sim/engine.h"

#include <QObject>

#include <cmath>

namespace gs::widgets {

namespace {
QString percent(double difference) {
    return QStringLiteral("%1%2 %")
        .arg(difference >= 0 ? "+" : "")
        .arg(100 * difference, 0, 'f', 1);
}

// Why the check was not done, in the user's words.
QString notDone(const evaluation::CrossEngineCheck& c) {
    if (!sim::engineAvailable(c.engine))
        return QObject::tr("other engine not available");
    QString why = QString::fromStdString(c.note);
    if (why.startsWith("not done: "))
        why = why.mid(10);
    return QObject::tr("not re-simulated (%1)").arg(why);
}
} // namespace

QString engineDisplayName(sim::Engine engine) {
    return engine == sim::Engine::Mujoco ? QStringLiteral("MuJoCo") : QStringLiteral("ODE");
}

QString crossEngineRatio(const RunOutcome& o) {
    const double own = o.result.bestFitness.speed_mps;
    if (!o.crossEngine.done || std::abs(own) < 1e-3)
        return QStringLiteral("\u2014");
    return QString::number(o.crossEngine.speed_mps / own, 'f', 2);
}

QString crossEngineSpeeds(const RunOutcome& o) {
    const evaluation::CrossEngineCheck& c = o.crossEngine;
    const QString own = QObject::tr("%1: %2 m/s on %3")
                            .arg(o.label)
                            .arg(o.result.bestFitness.speed_mps, 0, 'f', 3)
                            .arg(engineDisplayName(o.engine));
    if (!c.done)
        return QObject::tr("%1; %2: %3").arg(own, engineDisplayName(c.engine), notDone(c));
    return QObject::tr("%1, %2 m/s re-simulated on %3 (ratio %4)")
        .arg(own)
        .arg(c.speed_mps, 0, 'f', 3)
        .arg(engineDisplayName(c.engine), crossEngineRatio(o));
}

QString crossEngineFlag(const RunOutcome& o) {
    const evaluation::CrossEngineCheck& c = o.crossEngine;
    if (!c.done || !c.flagged)
        return {};
    return QObject::tr("on %1 it walks %2 % %3 than on %4 (more than %5 %): the gait may live on "
                       "an engine artefact")
        .arg(engineDisplayName(c.engine))
        .arg(100 * std::abs(c.difference), 0, 'f', 1)
        .arg(c.difference > 0 ? QObject::tr("faster") : QObject::tr("slower"),
             engineDisplayName(o.engine))
        .arg(100 * evaluation::kCrossEngineTolerance, 0, 'f', 0);
}

QString crossEngineCell(const RunOutcome& o) {
    const evaluation::CrossEngineCheck& c = o.crossEngine;
    if (!c.done)
        return notDone(c);
    return c.flagged ? QObject::tr("%1: engine artefact?").arg(percent(c.difference))
                     : QObject::tr("ok (%1)").arg(percent(c.difference));
}

} // namespace gs::widgets
