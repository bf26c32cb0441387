// The task pool behind parallelFor: results by index for any thread count, per-worker slots
// never shared, nested calls finish, exceptions reach the caller, and threads are reused.
#include "common/parallel.h"

#include <QTest>
#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

class TestTaskPool : public QObject {
    Q_OBJECT

private slots:
    void resultsDoNotDependOnThreads() {
        std::vector<double> one(1000), four(1000);
        gs::parallelFor(one.size(), 1, [&](size_t i, int) { one[i] = i * 0.5; });
        gs::parallelFor(four.size(), 4, [&](size_t i, int) { four[i] = i * 0.5; });
        QVERIFY(one == four);
    }

    void slotsAreNeverShared() {
        constexpr int kThreads = 4;
        std::vector<std::atomic<int>> inUse(kThreads);
        std::atomic<bool> clash{false}, outOfRange{false};
        gs::parallelFor(400, kThreads, [&](size_t, int slot) {
            if (slot < 0 || slot >= kThreads) {
                outOfRange = true;
                return;
            }
            if (inUse[slot]++ != 0)
                clash = true;
            volatile double x = 0;
            for (int k = 0; k < 2000; ++k)
                x = x + k;
            --inUse[slot];
        });
        QVERIFY(!outOfRange);
        QVERIFY(!clash);
    }

    void nestedCallsFinish() {
        std::vector<long> sums(8);
        gs::parallelFor(sums.size(), 4, [&](size_t i, int) {
            std::vector<long> inner(100);
            gs::parallelFor(inner.size(), 4, [&](size_t k, int) { inner[k] = long(i * 1000 + k); });
            sums[i] = std::accumulate(inner.begin(), inner.end(), 0L);
        });
        for (size_t i = 0; i < sums.size(); ++i)
            QCOMPARE(sums[i], long(i * 1000 * 100 + 4950));
    }

    void firstExceptionReachesTheCaller() {
        std::atomic<int> ran{0};
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, gs::parallelFor(50, 3, [&](size_t i, int) {
                                     ++ran;
                                     if (i == 7)
                                         throw std::runtime_error("index 7");
                                 }));
        QVERIFY(ran >= 8);
        // The pool still works afterwards.
        std::vector<int> v(10);
        gs::parallelFor(v.size(), 3, [&](size_t i, int) { v[i] = int(i); });
        QCOMPARE(v[9], 9);
    }

    void threadsAreReused() {
        for (int call = 0; call < 200; ++call)
            gs::parallelFor(16, 4, [](size_t, int) {});
        // The caller is one of the 4: at most 3 pool threads, however many calls were made.
        QVERIFY2(gs::taskPoolThreadCount() <= 3,
                 qPrintable(QString::number(gs::taskPoolThreadCount())));
    }
};

QTEST_APPLESS_MAIN(TestTaskPool)
#include "test_task_pool.moc"
