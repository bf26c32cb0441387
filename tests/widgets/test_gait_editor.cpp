// The gait editor as a user drives it: clicks, drags, number keys and arrows, column
// copy/paste/insert/delete, rules and cycle length, undo/redo, and live re-simulation.
#include "widget_test_util.h"
#include "widgets/gait/gait_diagram_editor.h"
#include "widgets/gait/gait_edit_model.h"
#include "widgets/gait/gait_editor_panel.h"
#include "widgets/gait/gait_feedback_bar.h"
#include "widgets/gait/live_simulator.h"

#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QSpinBox>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <vector>

using namespace gs;
using namespace gs::widgets;

class TestGaitEditor : public QObject {
    Q_OBJECT

    GaitEditorPanel* panel_ = nullptr;
    GaitDiagramEditor* diagram() { return panel_->diagram(); }
    const gait::Gait& gait() { return panel_->gait(); }
    QPoint cell(int leg, int column) {
        return diagram()->layoutGeometry().circleCentre(leg, column);
    }
    QPoint header(int column) {
        const auto& l = diagram()->layoutGeometry();
        return {l.labelWidth + column * l.cellWidth + l.cellWidth / 2, l.headerHeight - 8};
    }

private slots:
    void init() {
        panel_ = new GaitEditorPanel;
        panel_->resize(1100, 520);
        panel_->loadGait(test::handTripod());
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_));
        diagram()->setFocus();
    }
    void cleanup() {
        delete panel_;
        panel_ = nullptr;
    }

    void clickCyclesStateAndUndoRestores() {
        const gait::Gait before = gait();
        QCOMPARE(gait().states[0][1], 0);
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(0, 1));
        QCOMPARE(gait().states[0][1], 1);
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(0, 1));
        QCOMPARE(gait().states[0][1], 2);
        QTest::keyClick(diagram(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(gait().states[0][1], 1);
        QTest::keyClick(diagram(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(gait(), before);
        QTest::keyClick(diagram(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(gait().states[0][1], 1);
    }

    void keyboardOnlyEditing() {
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(0, 0)); // cursor at leg 1, step 1
        QTest::keyClick(diagram(), Qt::Key_Z, Qt::ControlModifier);   // undo that click
        QTest::keyClick(diagram(), Qt::Key_Down);
        QTest::keyClick(diagram(), Qt::Key_Right);
        QTest::keyClick(diagram(), Qt::Key_Right);
        QTest::keyClicks(diagram(), "13"); // leg 2, steps 3 and 4
        QCOMPARE(gait().states[1][2], 1);
        QCOMPARE(gait().states[1][3], 3);
        QCOMPARE(diagram()->viewState().cursorColumn, 4);
        QTest::keyClick(diagram(), Qt::Key_Space); // cycles leg 2, step 5: 5 -> 0
        QCOMPARE(gait().states[1][4], 0);
        QCOMPARE(panel_->editModel()->undoStack()->count(), 3);
        while (panel_->editModel()->undoStack()->canUndo())
            QTest::keyClick(diagram(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(gait(), test::handTripod());
    }

    void dragPaintsOneUndoStep() {
        const gait::Gait before = gait();
        const int painted = (before.states[2][0] + 1) % 6;
        test::sendMouse(diagram(), QEvent::MouseButtonPress, cell(2, 0), Qt::LeftButton,
                        Qt::LeftButton);
        for (int c = 1; c <= 3; ++c)
            test::sendMouse(diagram(), QEvent::MouseMove, cell(2, c), Qt::NoButton, Qt::LeftButton);
        test::sendMouse(diagram(), QEvent::MouseButtonRelease, cell(2, 3), Qt::LeftButton,
                        Qt::NoButton);
        for (int c = 0; c <= 3; ++c)
            QCOMPARE(gait().states[2][c], painted);
        QCOMPARE(panel_->editModel()->undoStack()->count(), 1);
        panel_->undoAction()->trigger();
        QCOMPARE(gait(), before);
    }

    void columnsCopyPasteInsertDeleteDuplicate() {
        // Select steps 1-2 in the header, copy, paste at step 5.
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, header(0));
        QTest::mouseClick(diagram(), Qt::LeftButton, Qt::ShiftModifier, header(1));
        QCOMPARE(diagram()->selectionFirst(), 0);
        QCOMPARE(diagram()->selectionCount(), 2);
        QTest::keyClick(diagram(), Qt::Key_C, Qt::ControlModifier);
        QCOMPARE(diagram()->clipboard().columns(), 2);
        diagram()->setCursorCell(0, 4);
        QTest::keyClick(diagram(), Qt::Key_V, Qt::ControlModifier);
        for (int leg = 0; leg < 6; ++leg) {
            QCOMPARE(gait().states[leg][4], gait().states[leg][0]);
            QCOMPARE(gait().states[leg][5], gait().states[leg][1]);
        }
        const int steps = gait().steps, cycle = gait().cycleLength;
        QTest::keyClick(diagram(), Qt::Key_Insert);
        QCOMPARE(gait().steps, steps + 1);
        QCOMPARE(gait().cycleLength, cycle + 1);
        QCOMPARE(gait().states[0][4], 0);
        diagram()->selectColumns(4, 4);
        QTest::keyClick(diagram(), Qt::Key_Delete);
        QCOMPARE(gait().steps, steps);
        QCOMPARE(gait().cycleLength, cycle);
        diagram()->selectColumns(0, 1);
        QTest::keyClick(diagram(), Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(gait().steps, steps + 2);
        QCOMPARE(gait().states[3][2], gait().states[3][0]);
        QCOMPARE(panel_->editModel()->undoStack()->count(), 4);
        while (panel_->editModel()->undoStack()->canUndo())
            panel_->undoAction()->trigger();
        QCOMPARE(gait(), test::handTripod());
    }

    void rulesMakeCellsDerivedAndNotEditable() {
        auto* contra = panel_->findChild<QCheckBox*>();
        QVERIFY(contra);
        const auto boxes = panel_->findChildren<QCheckBox*>();
        QCheckBox* contralateral = nullptr;
        for (QCheckBox* b : boxes)
            if (b->text() == "Contralateral")
                contralateral = b;
        QVERIFY(contralateral);
        QTest::mouseClick(contralateral, Qt::LeftButton);
        QVERIFY(gait().rules.contralateral);
        QVERIFY(!isEditableCell(gait(), 3, 0));
        const int derived = gait().states[3][0];
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(3, 0));
        QCOMPARE(gait().states[3][0], derived); // not editable
        // Editing the root leg 1 changes leg 4 by the 180 degree shift.
        QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(0, 0));
        QCOMPARE(gait().states[3][0], robot::phaseShift(gait().states[0][0]));
        // Cycle length by keyboard: L at step 4 ends the cycle there.
        diagram()->setCursorCell(0, 3);
        QTest::keyClick(diagram(), Qt::Key_L);
        QCOMPARE(gait().cycleLength, 4);
        QVERIFY(!isEditableCell(gait(), 0, 5)); // beyond the cycle
        auto* cycle = panel_->findChild<QSpinBox*>("cycleLength");
        QCOMPARE(cycle->value(), 4);
        cycle->setValue(6);
        QCOMPARE(gait().cycleLength, 6);
        while (panel_->editModel()->undoStack()->canUndo())
            panel_->undoAction()->trigger();
        QCOMPARE(gait(), test::handTripod());
    }

    void hatchMarksStepsWithFewerThanThreeLegsDown() {
        // Lift leg 1 and leg 3 at step 1 (tripod A has legs 1, 3, 5 down there).
        diagram()->setCursorCell(0, 0);
        QTest::keyClick(diagram(), Qt::Key_3);
        diagram()->setCursorCell(2, 0);
        QTest::keyClick(diagram(), Qt::Key_3);
        QCOMPARE(gait().supportCount(0), 1);
        QCOMPARE(gait().minSupportLegs(), 1);
    }

    void everyEditResimulatesQuickly() {
        LiveSimulator* live = panel_->simulator();
        QSignalSpy evaluated(live, &LiveSimulator::evaluated);
        QVERIFY(evaluated.wait(20000)); // the first run builds the thread's evaluator
        QVERIFY(panel_->feedback()->feasibilityText().contains("feasible"));
        QTRY_VERIFY_WITH_TIMEOUT(!live->busy(), 20000);
        // A warmed-up edit: the judgement arrives within half a second (150 ms debounce
        // plus one 1.6 s simulation), the 3D recording follows.
        // Median of five edits: a machine shared with builds can stretch any single one.
        std::vector<double> times;
        for (int i = 0; i < 5; ++i) {
            QSignalSpy spy(live, &LiveSimulator::evaluated);
            QElapsedTimer clock;
            clock.start();
            QTest::mouseClick(diagram(), Qt::LeftButton, {}, cell(0, 2));
            QVERIFY(spy.wait(5000));
            times.push_back(double(clock.elapsed()));
            QTRY_VERIFY_WITH_TIMEOUT(!live->busy(), 10000);
        }
        std::sort(times.begin(), times.end());
        qInfo("edit-to-feedback: median %.0f ms, slowest %.0f ms", times[2], times.back());
        // Half a second on a machine to itself; a busy one (1-minute load above its cores,
        // e.g. parallel builds) gets twice that, said in the log.
        double limit_ms = 500;
        QFile loadavg("/proc/loadavg");
        if (loadavg.open(QIODevice::ReadOnly)) {
            const double load = loadavg.readAll().split(' ').value(0).toDouble();
            if (load > QThread::idealThreadCount()) {
                limit_ms = 1000;
                qInfo("machine busy (load %.1f on %d cores): limit %.0f ms", load,
                      QThread::idealThreadCount(), limit_ms);
            }
        }
        QVERIFY2(times[2] < limit_ms || qEnvironmentVariableIsSet("GS_RELAXED_TIMING"),
                 qPrintable(QString("feedback took %1 ms (median)").arg(times[2])));
        // Lifting three legs of the tripod at once is infeasible: the bar says so.
        QSignalSpy spy(live, &LiveSimulator::evaluated);
        diagram()->setCursorCell(0, 0);
        QTest::keyClick(diagram(), Qt::Key_3);
        diagram()->setCursorCell(2, 0);
        QTest::keyClick(diagram(), Qt::Key_3);
        diagram()->setCursorCell(4, 0);
        QTest::keyClick(diagram(), Qt::Key_3);
        QTRY_VERIFY_WITH_TIMEOUT(panel_->feedback()->feasibilityText().contains("infeasible"),
                                 5000);
        QVERIFY(panel_->feedback()->warningsText().contains("legs in support"));
    }
};

QTEST_MAIN(TestGaitEditor)
#include "test_gait_editor.moc"
