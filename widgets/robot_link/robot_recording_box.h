#pragma once
// Recording experiments from the robot into a measurement data set: which experiments (the
// paper's eight, all 25 standard ones, or the gait being edited), the folder, progress, and
// "Open in workbench" once something was recorded.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace gs::widgets {

enum class RecordSet { PaperExperiments, StandardExperiments, CurrentGait };

class RobotRecordingBox : public QWidget {
    Q_OBJECT
public:
    explicit RobotRecordingBox(QWidget* parent = nullptr);

    RecordSet recordSet() const;
    void setRecordSet(RecordSet set);
    QString folder() const;
    void setFolder(const QString& folder);
    bool overwrite() const;

    void setRunning(bool running);
    void setProgress(double fraction);
    void setStatus(const QString& text);
    QString status() const;
    /// A data set is there to open in the workbench.
    void setRecorded(const QString& folder);

    QPushButton* recordButton() const { return record_; }
    QPushButton* openButton() const { return open_; }

signals:
    void recordRequested();
    void cancelRequested();
    void openInWorkbenchRequested(const QString& folder);

private:
    QComboBox* set_;
    QLineEdit* folder_;
    QPushButton* browse_;
    QCheckBox* overwrite_;
    QPushButton *record_, *cancel_, *open_;
    QProgressBar* bar_;
    QLabel* status_;
    QString recorded_;
};

} // namespace gs::widgets
