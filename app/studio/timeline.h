// Playback control for a take: play/pause, step +-1 and +-10 frames, a slider with optional
// markers (e.g. contact frames), the frame number and the time. Frames are 0-based; time is
// frame / fps seconds.
//
// Playback follows the wall clock (QElapsedTimer), not the number of timer ticks, so a slow
// repaint skips frames instead of slowing the take down. It stops at the last frame; play at
// the end starts again from the first.
//
// Keys (when the timeline or a widget forwarding to handleKey has focus): Space play/pause,
// Left/Right one frame, Shift+Left/Right ten frames, Home/End first/last.
#pragma once

#include <QColor>
#include <QElapsedTimer>
#include <QSlider>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <vector>

class QLabel;
class QToolButton;

namespace pairlab::studio {

struct TimelineMarker {
  int frame = 0;
  QColor color = QColor(214, 39, 40);
  QString label;  // tooltip text, e.g. "contact (simulator)"
};

// The slider with the markers painted over its groove.
class MarkerSlider : public QSlider {
  Q_OBJECT
 public:
  explicit MarkerSlider(QWidget* parent = nullptr);
  void setMarkers(std::vector<TimelineMarker> markers);
  const std::vector<TimelineMarker>& markers() const { return markers_; }
  // x of a frame's marker in slider coordinates (for tests and tooltips).
  int markerX(int frame) const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;  // tooltips of markers

 private:
  std::vector<TimelineMarker> markers_;
};

class Timeline : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kBigStep = 10;

  explicit Timeline(QWidget* parent = nullptr);

  // A take of `frames` frames at `fps`; resets to frame 0 and pauses. 0 frames disables.
  void setFrameCount(int frames, double fps);
  int frameCount() const { return frames_; }
  double fps() const { return fps_; }
  int frame() const { return frame_; }
  double timeSeconds() const;
  bool playing() const { return timer_.isActive(); }

  void setMarkers(std::vector<TimelineMarker> markers);
  const std::vector<TimelineMarker>& markers() const;

  // Handles the timeline keys; false when the key is not one of them.
  bool handleKey(int key, Qt::KeyboardModifiers modifiers);

  QString frameText() const;  // "frame 12 / 120   0.40 s"

 public slots:
  void setFrame(int frame);  // clamped to the take
  void step(int delta);
  void play();
  void pause();
  void togglePlay();

 signals:
  void frameChanged(int frame);
  void playingChanged(bool playing);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void tick();
  bool showFrame(int frame);  // false when nothing changed
  void updateControls();

  int frames_ = 0;
  double fps_ = 30.0;
  int frame_ = 0;
  int play_start_frame_ = 0;
  QElapsedTimer clock_;
  QTimer timer_;
  QToolButton* play_button_;
  QToolButton* back10_;
  QToolButton* back1_;
  QToolButton* forward1_;
  QToolButton* forward10_;
  MarkerSlider* slider_;
  QLabel* label_;
};

}  // namespace pairlab::studio
