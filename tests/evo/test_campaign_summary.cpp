// A campaign's files (core/evo/history_csv.h, campaign_summary.h, campaign_reading.h): a run's
// history CSV written and read back, the summary over seeds per stage with known numbers, its
// CSV read back to the same text, the paper's 90 % reading, and malformed files refused with
// the file, line, column and cell named.
#include "../common/expect_input_error.h"
#include "evo/campaign_reading.h"
#include "evo/campaign_summary.h"
#include "evo/history_csv.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace gs;
using namespace gs::evo;

namespace {

HistoryPoint point(int64_t iteration, int64_t evaluations, double best) {
    return {iteration, evaluations, best, best / 2, 8, best};
}

/// Two runs of stage 2 and one of stage 4 (best so far per new evaluations).
std::vector<StageHistory> campaign() {
    return {{"2", {point(0, 10, 0.01), point(5, 20, 0.05), point(9, 40, 0.08)}},
            {"4", {point(0, 10, 0.05), point(4, 20, 0.095), point(8, 30, 0.10)}},
            {"2", {point(0, 10, 0.03), point(6, 30, 0.06)}}};
}

const char* kSummaryHeader = "stage,evaluations,runs,mean_best_fitness,sd_best_fitness,"
                             "min_best_fitness,max_best_fitness,mean_best_speed_mps\n";

using gstest::expectError;

} // namespace

class TestCampaignSummary : public QObject {
    Q_OBJECT

private slots:
    void historyCsvReadsBackWhatItWrote() {
        const std::vector<HistoryPoint> h = {
            {0, 12, -0.125, -std::numeric_limits<double>::infinity(), 12, -0.125},
            {7, 20, 0.0812345678, std::nan(""), 10, 0.0812345678},
            {7, 31, 0.25, 0.125, 9, 0.25}};
        const std::string text = historyCsv(h);
        QVERIFY(text.rfind("iteration,evaluations,best,mean,population,best_speed_mps\n", 0) == 0);
        const std::vector<HistoryPoint> back = readHistoryCsv(text, "h.csv");
        QCOMPARE(back.size(), h.size());
        QCOMPARE(back[0].meanFitness, -std::numeric_limits<double>::infinity());
        QVERIFY(std::isnan(back[1].meanFitness));
        QCOMPARE(back[1].bestFitness, 0.0812345678);
        QCOMPARE(back[2], h[2]);
        QCOMPARE(historyCsv(back), text);
        // Windows line ends and blank lines are fine; a header alone is an empty history.
        QCOMPARE(readHistoryCsv("iteration,evaluations,best,mean,population,best_speed_mps\r\n"
                                "\r\n0,4,0.5,0.25,4,0.5\r\n",
                                "crlf.csv")
                     .size(),
                 size_t(1));
        QVERIFY(readHistoryCsv(historyCsv({}), "empty.csv").empty());
    }

    void malformedHistoryNamesFileLineAndCell() {
        const std::string header = "iteration,evaluations,best,mean,population,best_speed_mps\n";
        const auto read = [](std::string text) {
            return [text] { readHistoryCsv(text, "h-stage2-seed1.csv"); };
        };
        expectError(read(""), {"h-stage2-seed1.csv", "empty file", "iteration,evaluations"});
        expectError(read("iteration;evaluations\n"), {"h-stage2-seed1.csv", "line 1", "header"});
        expectError(read(header + "0,4,0.5,0.25,4\n"), {"line 2", "5 cells", "6"});
        expectError(read(header + "0,4,0.5,0.25,4,0.5\n\n3,9,0.5,5x,4,0.5\n"),
                    {"h-stage2-seed1.csv", "line 4, column mean", "not a number", "5x"});
        expectError(read(header + "0,4,0,5,0.25,4,0.5\n"), {"line 2", "7 cells", "decimal comma"});
        expectError(read(header + "0,4.5,0.5,0.25,4,0.5\n"),
                    {"line 2, column evaluations", "whole number", "4.5"});
        expectError(read(header + "0,-4,0.5,0.25,4,0.5\n"), {"column evaluations", "negative"});
        expectError(read(header + "5,4,0.5,0.25,4,0.5\n3,9,0.5,0.25,4,0.5\n"),
                    {"line 3, column iteration", "goes down", "5"});
        expectError(read(header + "5,40,0.5,0.25,4,0.5\n6,9,0.5,0.25,4,0.5\n"),
                    {"line 3, column evaluations", "goes down"});
    }

    void summaryPerStageOverSeeds() {
        const CampaignSummary s = summarizeCampaign(campaign(), 10, HistoryAxis::Evaluations);
        QCOMPARE(s.stages(), (std::vector<std::string>{"2", "4"}));
        const std::vector<SummaryRow> two = s.rowsOf("2");
        QCOMPARE(two.size(), size_t(4)); // x = 10..40: the last row at the largest x
        QCOMPARE(two[0].x, int64_t(10));
        QCOMPARE(two[0].runs, 2);
        QCOMPARE(two[0].mean, 0.02);
        QCOMPARE(two[0].sd, std::sqrt(2 * 0.01 * 0.01));
        QCOMPARE(two[1].mean, 0.04); // 0.05 and 0.03
        QCOMPARE(two[2].min, 0.05);  // 0.05 and 0.06
        QCOMPARE(two[2].max, 0.06);
        QCOMPARE(two[3].mean, 0.07); // 0.08 and 0.06
        const std::vector<SummaryRow> four = s.rowsOf("4");
        QCOMPARE(four.size(), size_t(4));
        QCOMPARE(four[1].mean, 0.095);
        QCOMPARE(four[1].sd, 0.0);
        QCOMPARE(four[3].mean, 0.10);
        // step 0: a hundredth of the largest x, at least 1
        QCOMPARE(summarizeCampaign(campaign(), 0, HistoryAxis::Evaluations).rowsOf("4").size(),
                 size_t(40 - 9));
        const CampaignSummary it = summarizeCampaign(campaign(), 3, HistoryAxis::Iterations);
        QCOMPARE(it.rowsOf("2").front().x, int64_t(3));
        QCOMPARE(it.rowsOf("2").front().mean, 0.02); // both at iteration 0
    }

    void summaryCsvReadsBackToTheSameText() {
        for (HistoryAxis axis : {HistoryAxis::Evaluations, HistoryAxis::Iterations}) {
            const CampaignSummary s = summarizeCampaign(campaign(), 5, axis);
            const std::string text = campaignSummaryCsv(s);
            const CampaignSummary back = readCampaignSummaryCsv(text, "fig14.csv");
            QCOMPARE(back.axis, axis);
            QCOMPARE(back.rows.size(), s.rows.size());
            QCOMPARE(campaignSummaryCsv(back), text);
            const std::string firstLine = text.substr(0, text.find('\n'));
            QVERIFY(isCampaignSummaryHeader(firstLine));
            QVERIFY(isCampaignSummaryHeader(firstLine + "\r"));
        }
        QVERIFY(campaignSummaryCsv(summarizeCampaign(campaign(), 10, HistoryAxis::Evaluations))
                    .rfind(kSummaryHeader, 0) == 0);
        QVERIFY(!isCampaignSummaryHeader("iteration,evaluations,best,mean,population,"
                                         "best_speed_mps"));
        QVERIFY(!isCampaignSummaryHeader("t,ref1_1"));
    }

    void malformedSummaryNamesFileLineAndCell() {
        const std::string header = kSummaryHeader;
        const auto read = [](std::string text) {
            return [text] { readCampaignSummaryCsv(text, "fig14.csv"); };
        };
        expectError(read("stage,evaluations\n"), {"fig14.csv", "line 1", "campaign summary"});
        expectError(read(header + "7,10,2,0.1,0,0.1,0.1,0.1\n"),
                    {"fig14.csv", "line 2, column stage", "unknown stage", "7"});
        expectError(read(header + "2,10,0,0.1,0,0.1,0.1,0.1\n"), {"column runs", "0"});
        expectError(read(header + "2,10,2,nan,0,0.1,0.1,0.1\n"),
                    {"line 2, column mean_best_fitness", "finite"});
        expectError(read(header + "2,10,2,0.1,0,0.1,0.1\n"), {"line 2", "7 cells"});
        expectError(read(header + "2,20,2,0.1,0,0.1,0.1,0.1\n2,10,2,0.1,0,0.1,0.1,0.1\n"),
                    {"line 3, column evaluations", "rise", "10"});
        expectError(read(header + "2,10,2,0.1,0,0.1,0.1,0.1\n4,10,2,0.1,0,0.1,0.1,0.1\n"
                                  "2,20,2,0.1,0,0.1,0.1,0.1\n"),
                    {"line 4, column stage", "together"});
    }

    void ninetyPercentOfTheFinalBest() {
        const std::vector<StageReading> r = readCampaign(campaign(), 0.9, HistoryAxis::Evaluations);
        QCOMPARE(r.size(), size_t(2));
        QCOMPARE(r[0].stage, std::string("2"));
        QCOMPARE(r[0].runs, 2);
        QCOMPARE(r[0].finalBest.mean, 0.07);
        QCOMPARE(r[0].xToFraction.mean, 35.0); // 0.072 at 40, 0.054 at 30
        QCOMPARE(r[1].xToFraction.mean, 20.0); // 0.09 at 20
        QCOMPARE(r[1].finalBest.sd, 0.0);
        // A negative final best is reached a tenth below it, not never.
        const std::vector<HistoryPoint> back = {point(0, 5, -0.9), point(3, 9, -0.54),
                                                point(6, 15, -0.5)};
        QCOMPARE(xToReachFraction(back, 0.9, HistoryAxis::Evaluations), std::optional<double>(9));
        QCOMPARE(xToReachFraction(back, 0.9, HistoryAxis::Iterations), std::optional<double>(3));
        QVERIFY(!xToReachFraction({}, 0.9, HistoryAxis::Evaluations));
    }
};

QTEST_GUILESS_MAIN(TestCampaignSummary)
#include "test_campaign_summary.moc"
