// Every malformed CSV case of shared/spec/measurement-format.md (each message names the file,
// line and column, and the value), and the forms the format tolerates.
#include "dataset_test_support.h"

#include <limits>

using namespace gs::ident;
using namespace gs::dataset_test;

class TestDatasetCsv : public QObject {
    Q_OBJECT

private slots:
    // --- CSV errors --------------------------------------------------------------------------
    void valueDoesNotParse_data() {
        QTest::addColumn<QString>("cell");
        QTest::addColumn<QString>("shown");
        QTest::addColumn<QString>("reason");
        QTest::newRow("decimal comma, quoted") << "\"0,0931\""
                                               << "0,0931"
                                               << "not a number";
        QTest::newRow("thousands space") << "1 234.5"
                                         << "1 234.5"
                                         << "not a number";
        QTest::newRow("thousands apostrophe") << "1'234.5"
                                              << "1'234.5"
                                              << "not a number";
        QTest::newRow("dangling exponent") << "1e"
                                           << "1e"
                                           << "not a number";
        QTest::newRow("two points") << "1.2.3"
                                    << "1.2.3"
                                    << "not a number";
        QTest::newRow("hex") << "0x10"
                             << "0x10"
                             << "not a number";
        QTest::newRow("word") << "abc"
                              << "abc"
                              << "not a number";
        QTest::newRow("unit suffix") << "0.09m"
                                     << "0.09m"
                                     << "not a number";
        QTest::newRow("nan") << "nan"
                             << "nan"
                             << "not a finite number";
        QTest::newRow("NaN") << "NaN"
                             << "NaN"
                             << "not a finite number";
        QTest::newRow("inf") << "-inf"
                             << "-inf"
                             << "not a finite number";
        QTest::newRow("overflow") << "1e999"
                                  << "1e999"
                                  << "not a finite number";
    }
    void valueDoesNotParse() {
        QFETCH(QString, cell);
        QFETCH(QString, shown);
        QFETCH(QString, reason);
        Scratch s;
        s.good(lines(
            {"# c", kHeader, row("0"), row("0.01", "0.17," + cell.toStdString() + ",-0.0456")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column foot1_y: " + reason.toStdString(),
                          "(value " + shown.toStdString() + ")");
    }

    void valueDoesNotParseInRef() {
        Scratch s;
        std::string bad = "0.01";
        for (int j = 0; j < 18; ++j)
            bad += j == 4 ? ",1,5" : ",0";
        s.good(lines({kHeader, row("0"), bad + ",0.17,0.09,-0.0456"}));
        // An unquoted decimal comma makes one cell too many.
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column 23: extra cell",
                          "decimal comma", "(value -0.0456)");
    }

    void acceptedNumberForms() {
        Scratch s;
        s.good(lines({kHeader, row("0", "+0.17,  1.5e-2 ,-4.56E-2"), row(".5", "5.,-0,1e0")}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.column("foot1_x")[0], 0.17);
        QCOMPARE(t.column("foot1_y")[0], 0.015);
        QCOMPARE(t.column("foot1_z")[0], -0.0456);
        QCOMPARE(t.t_s[1], 0.5);
        QCOMPARE(t.column("foot1_x")[1], 5.0);
        QCOMPARE(t.column("foot1_z")[1], 1.0);
    }

    void nonIncreasingT() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.02"), row("0.01")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column t:", "strictly increasing",
                          "line 3", "(value 0.01)");
    }

    void equalT() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01"), row("0.010")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 4, column t:", "strictly increasing",
                          "(value 0.010)");
    }

    void tooFewCells() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01", "0.17,0.09")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 3, column foot1_z:", "missing cell",
                          "21 cells", "has 22");
    }

    void tooManyCells() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("0.01", "0.17,0.09,-0.0456,7")}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column 23:", "extra cell",
                          "(value 7)");
    }

    void missingRefColumn() {
        Scratch s;
        std::string header = kHeader;
        header.erase(header.find(",ref4_2"), 7);
        std::string r0 = row("0");
        r0.erase(r0.find(",0"), 2);
        s.good(lines({"# one comment", header, r0}));
        EXPECT_LOAD_ERROR(
            s.folder(), s.path("exp1.csv") + ": line 2, column ref4_2:", "required column missing");
    }

    void missingTColumn() {
        Scratch s;
        std::string header = kHeader.substr(2); // drop "t,"
        std::string r0 = row("0").substr(2);
        s.good(lines({header, r0}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 1, column t:", "required column missing");
    }

    void emptyTCell() {
        Scratch s;
        s.good(lines({kHeader, row("0"), row("")}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 3, column t:", "empty cell");
    }

    void emptyRefCell() {
        Scratch s;
        std::string bad = "0.01";
        for (int j = 0; j < 18; ++j)
            bad += j == 17 ? "," : ",0";
        s.good(lines({kHeader, row("0"), bad + ",0.17,0.09,-0.0456"}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 3, column ref6_3:", "empty cell");
    }

    void duplicateColumn() {
        Scratch s;
        s.good(lines({kHeader + ",foot1_x", row("0") + ",1"}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 1, column foot1_x:", "duplicate column",
                          "column 20");
    }

    void semicolonSeparatedFile() {
        Scratch s;
        std::string header = kHeader, r0 = row("0");
        std::replace(header.begin(), header.end(), ',', ';');
        std::replace(r0.begin(), r0.end(), ',', ';');
        s.good(lines({header, r0}));
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv") + ": line 1:", "';'", "(value t;ref1_1");
    }

    void emptyCsvFile() {
        Scratch s;
        s.good("# nothing but a comment\n\n");
        EXPECT_LOAD_ERROR(s.folder(), s.path("exp1.csv"), "no header line");
    }

    // --- CSV tolerance -------------------------------------------------------------------------
    void commentsAndBlankLinesInTheMiddle() {
        Scratch s;
        s.good(lines({"# header comment", "", kHeader, row("0"), "# a note in the middle", "",
                      "   ", "  # indented comment", row("0.01"), row("0.02")}));
        const Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments[0].table.rows(), size_t(3));
        QCOMPARE(ds.experiments[0].table.t_s[2], 0.02);
        // Line numbers stay the file's own: the bad row is physical line 11.
        s.good(
            lines({"# header comment", "", kHeader, row("0"), "# a note in the middle", "", "   ",
                   "  # indented comment", row("0.01"), row("0.02"), row("0.03", "0.17,x,0")}));
        EXPECT_LOAD_ERROR(s.folder(),
                          s.path("exp1.csv") + ": line 11, column foot1_y:", "(value x)");
    }

    void columnsInAnyOrder() {
        Scratch s;
        // t last, the refs reversed, a measured column first: the header decides.
        std::string header = "foot1_z";
        std::string r0 = "-0.0456", r1 = "-0.0457";
        for (int j = 17; j >= 0; --j) {
            header += "," + refColumnName(j);
            r0 += "," + std::to_string(j);
            r1 += ",0";
        }
        header += ",foot1_y,foot1_x,t";
        s.good(lines({header, r0 + ",0.09,0.17,0", r1 + ",0.091,0.171,0.5"}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.columns.front(), std::string("foot1_z"));
        QCOMPARE(t.columns.back(), std::string("t"));
        QCOMPARE(t.t_s[1], 0.5);
        QCOMPARE(t.refs_deg[0][17], 17.0);
        QCOMPARE(t.refs_deg[0][3], 3.0);
        QCOMPARE(t.column("foot1_x")[1], 0.171);
    }

    void emptyMeasuredCellIsNaN() {
        Scratch s;
        s.good(lines({kHeader, row("0", "0.17,0.09,-0.0456"), row("0.01", ",0.09,"),
                      row("0.02", "0.171,  ,-0.0457")}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.rows(), size_t(3));
        QCOMPARE(t.column("foot1_x")[0], 0.17);
        QVERIFY(std::isnan(t.column("foot1_x")[1]));
        QVERIFY(std::isnan(t.column("foot1_z")[1]));
        QVERIFY(std::isnan(t.column("foot1_y")[2]));
        QCOMPARE(t.column("foot1_x")[2], 0.171);
    }

    void bomCrlfAndQuotedHeaderTolerated() {
        Scratch s;
        std::string header = kHeader;
        header.replace(0, 1, "\"t\"");
        s.good("\xEF\xBB\xBF# exported\r\n" + header + "\r\n" + row("0") + "\r\n" + row("0.01") +
               "\r\n" + row("0.02")); // no final newline either
        const Dataset ds = loadDataset(s.folder());
        QCOMPARE(ds.experiments[0].table.rows(), size_t(3));
        QCOMPARE(ds.experiments[0].table.column("foot1_z")[2], -0.0456);
    }

    void unknownColumnIsAWarning() {
        Scratch s;
        s.good(lines(
            {kHeader + ",temperature,Foot1_x", row("0") + ",21.5,oops", row("0.01") + ",21.6,"}));
        const Dataset ds = loadDataset(s.folder());
        const ExperimentTable& t = ds.experiments[0].table;
        QCOMPARE(t.rows(), size_t(2));
        QVERIFY(!t.has("temperature"));
        QCOMPARE(t.columns.size(), size_t(22));
        QCOMPARE(ds.warnings.size(), size_t(2));
        QVERIFY(ds.warnings[0].find(s.path("exp1.csv") + ": line 1, column temperature") == 0);
        QVERIFY(ds.warnings[1].find("column Foot1_x") != std::string::npos);
    }

    // fuzz_dataset_csv's round trip: a t the reader takes (any finite value) made the writer
    // throw "formatTime: cannot format a time" beyond 1e57 s (a 64-byte buffer).
    void hugeTimesAreWrittenAndReadBack() {
        const ExperimentTable t = parseExperimentCsv(
            lines({kHeader, row("0"), row("1e300"), row("1.7976931348623157e308")}), "huge.csv");
        Experiment x;
        x.id = "huge";
        x.file = "huge.csv";
        x.table = t;
        const ExperimentTable back = parseExperimentCsv(experimentCsvText(x), "written.csv");
        QCOMPARE(back.rows(), size_t(3));
        QCOMPARE(back.t_s[1], 1e300);
        QCOMPARE(back.t_s[2], std::numeric_limits<double>::max());
        QCOMPARE(back.column("foot1_z"), t.column("foot1_z"));
    }
};

QTEST_APPLESS_MAIN(TestDatasetCsv)
#include "test_dataset_csv.moc"
