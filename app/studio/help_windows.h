#pragma once
// The Help menu's windows: the user guide (resources/help/guide.md, built into the program),
// the keyboard shortcuts (read from the window's actions, so the list is never stale) and the
// About box naming the versions of the libraries the studio was built with.
#include <QString>

class QDialog;
class QWidget;

namespace gs::studio {

/// The guide in a QTextBrowser (objectName "helpWindow", browser "guideBrowser").
QDialog* makeGuideWindow(QWidget* parent);
/// A table of every action under `window` that has a shortcut (objectName "shortcutsWindow").
QDialog* makeShortcutsWindow(QWidget* window);
/// The About box's text: the studio's version and those of Qt, ODE, Eigen, QCustomPlot,
/// nlohmann-json, pagmo and Ceres.
QString aboutText();

} // namespace gs::studio
