#pragma once
// The 3D panel: a scene view (GPU or headless), the playback bar under it and a small
// toolbar for what to overlay (shadows, contacts, support polygon, centre of mass, trails,
// follow camera). Owns its PlaybackController; the app hands it recordings.
#include "render/robot_recording.h"
#include "render/robot_scene.h"

#include <QWidget>

class QLabel;

namespace gs::widgets {

class PlaybackBar;
class PlaybackController;
class SceneView;

enum class ViewBackend {
    OpenGL,   ///< RobotView (QOpenGLWidget)
    Headless, ///< RobotImageView (OSMesa), for the offscreen platform
};
/// Headless under QT_QPA_PLATFORM=offscreen (or minimal), OpenGL otherwise.
ViewBackend defaultViewBackend();

class RobotViewPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobotViewPanel(ViewBackend backend, QWidget* parent = nullptr);

    void setRecording(render::RecordingPtr recording);
    /// A translucent second robot (e.g. measured motion) drawn at the same time; null: none.
    void setGhost(render::RecordingPtr ghost);
    void setCaption(const QString& text);

    PlaybackController* playback() const { return playback_; }
    PlaybackBar* playbackBar() const { return bar_; }
    SceneView* view() const { return view_; }
    render::SceneOptions sceneOptions() const { return options_; }

private:
    void showFrame(int frame);
    QWidget* makeToolbar();

    PlaybackController* playback_;
    SceneView* view_ = nullptr;
    PlaybackBar* bar_;
    QLabel* caption_;
    render::RecordingPtr ghost_;
    render::SceneOptions options_;
};

} // namespace gs::widgets
