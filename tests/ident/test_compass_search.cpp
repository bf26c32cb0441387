// The compass search (ident/optimizers.h) on error functions whose minimum is known: a smooth
// bowl, a bowl with a ripple finer than a finite-difference probe (the shape of a floor
// experiment's error), a minimum outside the box, and its evaluation budget.
#include "ident/optimizers.h"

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
};

QTEST_APPLESS_MAIN(TestCompassSearch)
#include "test_compass_search.moc"
