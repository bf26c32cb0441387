// The CSV line reader and cell splitter shared by the data-set reader and the campaign files:
// line numbers as an editor shows them, quoted cells, and the places error messages name.
#include "common/csv_lines.h"

#include <QTest>

using namespace gs;

class TestCsvLines : public QObject {
    Q_OBJECT

private slots:
    void blankAndCommentLinesKeepTheirNumbers() {
        const std::string text = "# a comment\r\nt,ref\n\n  # indented comment\n0,1\r\n1,2";
        const auto lines = meaningfulCsvLines(text, CsvComments::HashLines);
        QCOMPARE(lines.size(), size_t(3));
        QCOMPARE(lines[0].text, std::string_view("t,ref"));
        QCOMPARE(lines[0].number, 2);
        QCOMPARE(lines[1].text, std::string_view("0,1")); // the '\r' is not part of it
        QCOMPARE(lines[1].number, 5);
        QVERIFY(lines[1].endsWithNewline);
        QCOMPARE(lines[2].number, 6);
        QVERIFY(!lines[2].endsWithNewline);
        // without comments the '#' line is a row
        QCOMPARE(meaningfulCsvLines(text, CsvComments::None).size(), size_t(5));
    }

    void quotedCellsKeepTheirCommas() {
        const auto cells = splitCsvCells(" a ,\"b, c\",\"say \"\"hi\"\"\",\t");
        QCOMPARE(cells.size(), size_t(4));
        QCOMPARE(cells[0], std::string("a"));
        QCOMPARE(cells[1], std::string("b, c"));
        QCOMPARE(cells[2], std::string("say \"hi\""));
        QCOMPARE(cells[3], std::string());
    }

    void errorPlacesAndQuotedCells() {
        QCOMPARE(csvPlace(12, "trunk_y"), std::string("line 12, column trunk_y"));
        QCOMPARE(shortenedCell("0.25"), std::string("0.25"));
        const std::string longCell(80, 'x');
        const std::string cut = shortenedCell(longCell);
        QCOMPARE(cut.size(), size_t(60));
        QCOMPARE(cut.substr(57), std::string("..."));
        QCOMPARE(shortenedCell(std::string(60, 'y')), std::string(60, 'y'));
    }
};

QTEST_MAIN(TestCsvLines)
#include "test_csv_lines.moc"
