// The profile probes of a compass-searched fit (ident/profile_check.h) on error functions whose
// shape is known: a parameter the error does not see is undetermined, with the probed interval;
// one it does see is determined after one probe per side; a fit at the end of the box, a
// one-sided valley, and the box's end within the probes' reach.
#include "ident/profile_check.h"

#include <QTest>

using namespace gs;

class TestProfileCheck : public QObject {
    Q_OBJECT
private slots:
    void aParameterTheErrorDoesNotSeeIsUndetermined() {
        int calls = 0;
        const auto error = [&](const std::vector<double>& u) {
            ++calls;
            return 1 + 10 * (u[0] - 0.5) * (u[0] - 0.5); // u[1] changes nothing
        };
        const auto p = ident::profileCoordinates(error, {0.5, 0.4}, 1.0);
        QCOMPARE(p.size(), size_t(2));
        QVERIFY(p[0].determined());
        QCOMPARE(p[0].lo, 0.5); // a probe at ±0.05 already fits 2.5 % worse
        QCOMPARE(p[0].hi, 0.5);
        QCOMPARE(p[0].probes.size(), size_t(2));
        QVERIFY(!p[1].determined());
        QVERIFY(std::abs(p[1].lo - 0.1) < 1e-12); // as far as the probes reach: ±0.3
        QVERIFY(std::abs(p[1].hi - 0.7) < 1e-12);
        QCOMPARE(p[1].probes.size(), size_t(6));
        QCOMPARE(calls, 8); // no pair: u[1] alone is undetermined already
        QVERIFY(p[0].tradesWith.empty() && p[1].tradesWith.empty());
        for (size_t k = 1; k < p[1].probes.size(); ++k) // sorted by where they were taken
            QVERIFY(p[1].probes[k - 1].at < p[1].probes[k].at);
    }

    void parametersThatTradeOffAreUndetermined() {
        // a valley along u0 + u1 = 1: each alone fits 2.5 % worse at ±0.05, together they fit
        // as well (a payload's mass against the trunk's)
        const auto valley = [](const std::vector<double>& u) {
            return 1 + 10 * (u[0] + u[1] - 1) * (u[0] + u[1] - 1);
        };
        const auto p = ident::profileCoordinates(valley, {0.5, 0.5, 0.3}, 1.0);
        QVERIFY(p[0].closedBelow && p[0].closedAbove && p[1].closedBelow && p[1].closedAbove);
        QVERIFY(!p[0].determined() && !p[1].determined());
        QCOMPARE(p[0].tradesWith, std::vector<size_t>{1});
        QCOMPARE(p[1].tradesWith, std::vector<size_t>{0});
        QVERIFY(p[2].tradesWith.empty()); // flat alone: undetermined by its own probes
        QVERIFY(!p[2].determined() && p[2].lo < 0.3 && p[2].hi > 0.3);

        const auto bowl = [](const std::vector<double>& u) {
            return 1 + 10 * (u[0] - 0.5) * (u[0] - 0.5) + 10 * (u[1] - 0.5) * (u[1] - 0.5);
        };
        for (const auto& c : ident::profileCoordinates(bowl, {0.5, 0.5}, 1.0))
            QVERIFY(c.determined());
    }

    void aFitThatStoppedShortMovesToItsBetterProbe() {
        // a search that ran out of budget at 0.5 on the way to 0.62: the probes at 0.55 and 0.65
        // fit better, the fit moves to the lower; there the probe at 0.6 fits better still, and
        // the fit moves on to it; there no probe does, and the probes' curvature puts the
        // minimum at 0.62: the fit moves there
        const auto slope = [](const std::vector<double>& u) {
            return 1 + 10 * (u[0] - 0.62) * (u[0] - 0.62) + 10 * (u[1] - 0.3) * (u[1] - 0.3);
        };
        const std::vector<double> stopped = {0.5, 0.3};
        const auto s = ident::profileAndSettle(slope, stopped, slope(stopped));
        QCOMPARE(s.moves, 3);
        QVERIFY(s.movedByCurvature && !s.movedAlongValley);
        QVERIFY(std::abs(s.best[0] - 0.62) < 1e-9);
        QVERIFY(std::abs(s.best[1] - 0.3) < 1e-12);
        QCOMPARE(s.bestError, slope(s.best));
        QVERIFY(s.coordinates[0].determined() && s.coordinates[1].determined());
        for (const auto& probe : s.coordinates[1].probes) // profiled at the new point
            QVERIFY(std::abs(probe.at - 0.3) > 0.04);
        // a fit at its minimum stays
        const std::vector<double> minimum = {0.62, 0.3};
        const auto m = ident::profileAndSettle(slope, minimum, slope(minimum));
        QVERIFY(!m.moved());
        QCOMPARE(m.best, minimum);
    }

    /// A search that stopped on its start grid, the minimum between the probes, which all rise:
    /// the quadratic model of the axis and pair probes puts the fit on the minimum.
    void aFitBetweenItsProbesMovesToTheirCurvaturesMinimum() {
        const auto bowl = [](const std::vector<double>& w) {
            const double x = w[0] - 0.41, y = w[1] - 0.52;
            return 2 + 40 * x * x + 30 * x * y + 50 * y * y;
        };
        const std::vector<double> grid = {0.4, 0.5};
        const auto s = ident::profileAndSettle(bowl, grid, bowl(grid));
        QCOMPARE(s.moves, 1);
        QVERIFY(s.movedByCurvature && !s.movedAlongValley);
        QVERIFY2(std::abs(s.best[0] - 0.41) < 1e-9 && std::abs(s.best[1] - 0.52) < 1e-9,
                 qPrintable(QString("%1, %2").arg(s.best[0]).arg(s.best[1])));
        QVERIFY(s.coordinates[0].determined() && s.coordinates[1].determined());
    }

    /// A narrow valley across the axes: at (0.5, 0.5) every axis probe rises, but the
    /// valley's floor falls along (1, 1) to x + y = 1.3. Where the floor is a parabola, the
    /// quadratic model goes straight to its minimum; where it is not (a V), the model has no
    /// minimum, and the probes along the direction of least curvature move the fit.
    void aFitInAValleyAcrossTheAxesMovesAlongIt() {
        const auto valley = [](const std::vector<double>& w) {
            return 100 * std::pow(w[0] - w[1], 2) + std::pow(w[0] + w[1] - 1.3, 2) + 0.01;
        };
        const std::vector<double> stopped = {0.5, 0.5};
        const auto s = ident::profileAndSettle(valley, stopped, valley(stopped));
        QVERIFY(s.moved() && s.movedByCurvature);
        QVERIFY(std::abs(s.best[0] - 0.65) < 1e-9 && std::abs(s.best[1] - 0.65) < 1e-9);
        const std::vector<double> minimum = {0.65, 0.65};
        const auto m = ident::profileAndSettle(valley, minimum, valley(minimum));
        QVERIFY(!m.moved() && !m.movedAlongValley);

        const auto vee = [](const std::vector<double>& w) {
            return 100 * std::pow(w[0] - w[1], 2) + 0.2 * std::abs(w[0] + w[1] - 1.3) + 0.01;
        };
        const auto v = ident::profileAndSettle(vee, stopped, vee(stopped));
        QVERIFY(v.moved() && v.movedAlongValley);
        QVERIFY(v.bestError < vee(stopped));
        QVERIFY2(std::abs(v.best[0] - v.best[1]) < 1e-9, std::to_string(v.best[1]).c_str());
        QVERIFY(std::abs(v.best[0] + v.best[1] - 1.3) < std::abs(1.0 - 1.3));
    }

    void aShallowValleyGivesItsWidth() {
        // within 1 % of the minimum for |u - 0.5| < 0.1: the probes at ±0.05 fit, those at
        // ±0.15 do not
        const auto error = [](const std::vector<double>& u) {
            return 1 + (u[0] - 0.5) * (u[0] - 0.5);
        };
        const auto p = ident::profileCoordinates(error, {0.5}, 1.0);
        QVERIFY(p[0].determined());
        QVERIFY(std::abs(p[0].lo - 0.45) < 1e-12);
        QVERIFY(std::abs(p[0].hi - 0.55) < 1e-12);
    }

    void aFitAtTheEndOfTheBoxIsClosedThere() {
        const auto error = [](const std::vector<double>& u) { return 1 + u[0]; };
        const auto p = ident::profileCoordinates(error, {0.0}, 1.0);
        QVERIFY(p[0].closedBelow && p[0].closedAbove);
        QCOMPARE(p[0].probes.size(), size_t(1)); // nothing to probe below 0
    }

    void aOneSidedValleyIsUndetermined() {
        // the error rises above 0.5 and not at all below: the data give a bound, no estimate
        const auto error = [](const std::vector<double>& u) {
            return 1 + std::max(0.0, u[0] - 0.5);
        };
        const auto p = ident::profileCoordinates(error, {0.5}, 1.0);
        QVERIFY(!p[0].closedBelow);
        QVERIFY(p[0].closedAbove);
        QVERIFY(!p[0].determined());
        QVERIFY(std::abs(p[0].lo - 0.2) < 1e-12);
        QCOMPARE(p[0].hi, 0.5);
    }

    void theProbesStopAtTheBox() {
        const auto error = [](const std::vector<double>& u) {
            for (double x : u)
                if (x < 0 || x > 1)
                    qFatal("asked outside [0, 1]: %f", x);
            return 2.0;
        };
        const auto p = ident::profileCoordinates(error, {0.9}, 2.0);
        QVERIFY(!p[0].determined());
        QCOMPARE(p[0].hi, 1.0); // 0.95, then the box's end: no third probe above
        QVERIFY(std::abs(p[0].lo - 0.6) < 1e-12);
        QCOMPARE(p[0].probes.size(), size_t(5));
    }

    void theTextNamesWhatTheDataLeaveOpen() {
        std::vector<ident::ParameterProfile> profiles = {
            {"trunk_mass", 0.8, 3.1, 0.78, 0.82, true, {}, {}},
            {"soft_floor.stiffness_n_per_m", 1500, 3.1, 700, 2600, false, {}, {}}};
        const std::string text = ident::undeterminedText(profiles);
        QVERIFY2(text.find("soft_floor.stiffness_n_per_m") != std::string::npos, text.c_str());
        QVERIFY2(text.find("700 to 2600") != std::string::npos, text.c_str());
        QVERIFY2(text.find("trunk_mass") == std::string::npos, text.c_str());
        profiles.push_back({"payload.mass_kg", 0.4, 3.1, 0.4, 0.4, false, {}, {"trunk_mass"}});
        const std::string traded = ident::undeterminedText(profiles);
        QVERIFY2(traded.find("payload.mass_kg (it trades off with trunk_mass") != std::string::npos,
                 traded.c_str());
        profiles.pop_back();
        profiles.pop_back();
        QCOMPARE(ident::undeterminedText(profiles), std::string());
        const Json j = ident::profilesToJson(profiles);
        QCOMPARE(j[0]["parameter"].get<std::string>(), std::string("trunk_mass"));
        QCOMPARE(j[0]["determined"].get<bool>(), true);
        QCOMPARE(j[0]["interval"][1].get<double>(), 0.82);
    }
};

QTEST_APPLESS_MAIN(TestProfileCheck)
#include "test_profile_check.moc"
