// The compass search (ident/optimizers.h) on error functions whose minimum is known: a smooth
// bowl, a bowl with a ripple finer than a finite-difference probe (the shape of a floor
// experiment's error), a minimum outside the box, and its evaluation budget; the log-scale
// coordinates it walks in for parameters spanning a decade or more.
#include "ident/optimizers.h"
#include "ident/search_scale.h"

#include <QTest>
#include <cmath>

using namespace gs;

namespace {

double bowl(const std::vector<double>& u, const std::vector<double>& target) {
    double sum = 0;
    for (size_t i = 0; i < u.size(); ++i)
        sum += (u[i] - target[i]) * (u[i] - target[i]);
    return sum;
}

} // namespace

class TestCompassSearch : public QObject {
    Q_OBJECT
private slots:
    void findsTheMinimumOfABowl() {
        const std::vector<double> target = {0.71, 0.23, 0.5};
        const ident::SearchResult r =
            ident::searchCompass([&](const std::vector<double>& u) { return bowl(u, target); },
                                 {0.2, 0.8, 0.5}, 0.05, 0.001, 500);
        for (size_t i = 0; i < target.size(); ++i)
            QVERIFY2(std::abs(r.best[i] - target[i]) < 0.002,
                     qPrintable(QString::number(r.best[i])));
        QCOMPARE(r.bestError, bowl(r.best, target));
    }

    void walksThroughARippleFinerThanItsStep() {
        // a ripple of 0.005 peak to peak (under 2 % of the start's error) every 0.004: its
        // slope (up to ±3.9) dwarfs the bowl's within 0.1 of the target, so a derivative from
        // a small probe points anywhere
        const std::vector<double> target = {0.8, 0.3};
        auto rough = [&](const std::vector<double>& u) {
            return bowl(u, target) + 0.0025 * (1 + std::sin(2 * M_PI * u[0] / 0.004));
        };
        const ident::SearchResult r = ident::searchCompass(rough, {0.3, 0.6}, 0.05, 0.005, 100);
        QVERIFY2(std::abs(r.best[0] - 0.8) < 0.03, qPrintable(QString::number(r.best[0])));
        QVERIFY2(std::abs(r.best[1] - 0.3) < 0.03, qPrintable(QString::number(r.best[1])));
    }

    void staysInTheBox() {
        const std::vector<double> target = {1.3, -0.4};
        const ident::SearchResult r = ident::searchCompass(
            [&](const std::vector<double>& u) {
                for (double x : u)
                    if (x < 0 || x > 1)
                        qFatal("asked outside [0, 1]: %f", x);
                return bowl(u, target);
            },
            {0.5, 0.5}, 0.1, 0.001, 200);
        QCOMPARE(r.best[0], 1.0);
        QCOMPARE(r.best[1], 0.0);
    }

    void keepsToItsBudget() {
        int calls = 0;
        const std::vector<double> target = {0.9, 0.1, 0.9, 0.1};
        const ident::SearchResult r = ident::searchCompass(
            [&](const std::vector<double>& u) {
                ++calls;
                return bowl(u, target);
            },
            {0.5, 0.5, 0.5, 0.5}, 0.01, 1e-6, 25);
        QCOMPARE(calls, 25);
        QVERIFY(r.bestError < bowl({0.5, 0.5, 0.5, 0.5}, target));
    }

    void wideParametersAreSearchedOnALogScale() {
        // a floor's stiffness (200 … 50000 N/m), a payload's y (−0.1 … 0.1 m), a trunk mass
        // (0.5 … 2 kg): only the first spans a decade of positive values
        const std::vector<ident::Bounds> bounds = {{200, 50000}, {-0.1, 0.1}, {0.5, 2}};
        const ident::SearchScale scale(bounds);
        QVERIFY(scale.logarithmic(0));
        QVERIFY(!scale.logarithmic(1) && !scale.logarithmic(2));
        const auto physical = [&](const std::vector<double>& u, size_t i) {
            return bounds[i].lo + u[i] * (bounds[i].hi - bounds[i].lo);
        };
        const std::vector<double> u = {(1500.0 - 200) / 49800, 0.3, 0.6};
        const std::vector<double> w = scale.fromObjective(u);
        const std::vector<double> back = scale.toObjective(w);
        for (size_t i = 0; i < u.size(); ++i)
            QVERIFY(std::abs(back[i] - u[i]) < 1e-12);
        QCOMPARE(w[1], u[1]);
        QCOMPARE(w[2], u[2]);
        // a step is a ratio: the search's first step (0.05) from 1500 N/m is x1.32 either way,
        // its smallest (0.005) x1.028; on the linear scale it would be 1500 +- 2490 N/m
        for (double step : {0.05, 0.005}) {
            const double ratio = std::exp(step * std::log(250.0));
            std::vector<double> up = w, down = w;
            up[0] += step;
            down[0] -= step;
            QVERIFY(std::abs(physical(scale.toObjective(up), 0) / 1500 - ratio) < 1e-9);
            QVERIFY(std::abs(1500 / physical(scale.toObjective(down), 0) - ratio) < 1e-9);
        }
        // the ends of the range stay the ends
        QCOMPARE(scale.toObjective({0, 0, 0})[0], 0.0);
        QCOMPARE(scale.toObjective({1, 0, 0})[0], 1.0);
    }
};

QTEST_APPLESS_MAIN(TestCompassSearch)
#include "test_compass_search.moc"
