#include "app/studio/timeline.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace pairlab::studio {

MarkerSlider::MarkerSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
  setFocusPolicy(Qt::NoFocus);  // keys go to the Timeline, which knows Shift+arrows
  setMouseTracking(true);
}

void MarkerSlider::setMarkers(std::vector<TimelineMarker> markers) {
  markers_ = std::move(markers);
  update();
}

int MarkerSlider::markerX(int frame) const {
  QStyleOptionSlider option;
  initStyleOption(&option);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
  const int span = std::max(1, groove.width() - handle.width());
  return groove.x() + handle.width() / 2 +
         QStyle::sliderPositionFromValue(minimum(), maximum(), frame, span);
}

void MarkerSlider::paintEvent(QPaintEvent* event) {
  QSlider::paintEvent(event);
  if (markers_.empty()) return;
  QPainter painter(this);
  for (const TimelineMarker& marker : markers_) {
    if (marker.frame < minimum() || marker.frame > maximum()) continue;
    const int x = markerX(marker.frame);
    painter.setPen(QPen(marker.color, 2));
    painter.drawLine(x, 1, x, height() - 2);
  }
}

bool MarkerSlider::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    for (const TimelineMarker& marker : markers_) {
      if (std::abs(markerX(marker.frame) - help->pos().x()) <= 3) {
        QToolTip::showText(help->globalPos(),
                           tr("%1 at frame %2").arg(marker.label).arg(marker.frame), this);
        return true;
      }
    }
    QToolTip::hideText();
    return true;
  }
  return QSlider::event(event);
}

namespace {
QToolButton* makeButton(const QString& text, const QString& tip, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setText(text);
  button->setToolTip(tip);
  button->setFocusPolicy(Qt::NoFocus);
  button->setAutoRaise(true);
  return button;
}
}  // namespace

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 2, 4, 2);
  back10_ = makeButton(QStringLiteral("≪"), tr("Back 10 frames (Shift+Left)"), this);
  back1_ = makeButton(QStringLiteral("‹"), tr("Back 1 frame (Left)"), this);
  play_button_ = makeButton(tr("Play"), tr("Play / pause (Space)"), this);
  play_button_->setMinimumWidth(56);
  forward1_ = makeButton(QStringLiteral("›"), tr("Forward 1 frame (Right)"), this);
  forward10_ = makeButton(QStringLiteral("≫"), tr("Forward 10 frames (Shift+Right)"), this);
  slider_ = new MarkerSlider(this);
  label_ = new QLabel(this);
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance("frame 0000 / 0000   000.00 s"));
  for (QWidget* w :
       std::initializer_list<QWidget*>{back10_, back1_, play_button_, forward1_, forward10_})
    row->addWidget(w);
  row->addWidget(slider_, 1);
  row->addWidget(label_);

  connect(back10_, &QToolButton::clicked, this, [this] { step(-kBigStep); });
  connect(back1_, &QToolButton::clicked, this, [this] { step(-1); });
  connect(forward1_, &QToolButton::clicked, this, [this] { step(1); });
  connect(forward10_, &QToolButton::clicked, this, [this] { step(kBigStep); });
  connect(play_button_, &QToolButton::clicked, this, &Timeline::togglePlay);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (value != frame_) setFrame(value);
  });
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &Timeline::tick);
  updateControls();
}

void Timeline::setFrameCount(int frames, double fps) {
  pause();
  frames_ = std::max(0, frames);
  fps_ = fps > 0 ? fps : 30.0;
  frame_ = 0;
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, frames_ - 1));
    slider_->setValue(0);
  }
  updateControls();
  emit frameChanged(frame_);
}

double Timeline::timeSeconds() const {
  return frame_ / fps_;
}

void Timeline::setMarkers(std::vector<TimelineMarker> markers) {
  slider_->setMarkers(std::move(markers));
}

const std::vector<TimelineMarker>& Timeline::markers() const {
  return slider_->markers();
}

void Timeline::setFrame(int frame) {
  if (!showFrame(frame)) return;
  if (playing()) {  // a jump while playing continues from the new place
    play_start_frame_ = frame_;
    clock_.restart();
  }
}

bool Timeline::showFrame(int frame) {
  if (frames_ == 0) return false;
  const int clamped = std::clamp(frame, 0, frames_ - 1);
  if (clamped == frame_) return false;
  frame_ = clamped;
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  updateControls();
  emit frameChanged(frame_);
  return true;
}

void Timeline::step(int delta) {
  pause();
  setFrame(frame_ + delta);
}

void Timeline::play() {
  if (frames_ <= 1 || playing()) return;
  if (frame_ >= frames_ - 1) setFrame(0);
  play_start_frame_ = frame_;
  clock_.start();
  timer_.start(std::max(1, static_cast<int>(std::lround(1000.0 / fps_))));
  updateControls();
  emit playingChanged(true);
}

void Timeline::pause() {
  if (!playing()) return;
  timer_.stop();
  updateControls();
  emit playingChanged(false);
}

void Timeline::togglePlay() {
  playing() ? pause() : play();
}

void Timeline::tick() {
  const int target =
      play_start_frame_ + static_cast<int>(std::floor(clock_.elapsed() * fps_ / 1000.0));
  if (target >= frames_ - 1) {
    showFrame(frames_ - 1);
    pause();
    return;
  }
  showFrame(target);
}

bool Timeline::handleKey(int key, Qt::KeyboardModifiers modifiers) {
  const int big = (modifiers & Qt::ShiftModifier) ? kBigStep : 1;
  switch (key) {
    case Qt::Key_Space:
      togglePlay();
      return true;
    case Qt::Key_Left:
      step(-big);
      return true;
    case Qt::Key_Right:
      step(big);
      return true;
    case Qt::Key_Home:
      step(-frames_);
      return true;
    case Qt::Key_End:
      step(frames_);
      return true;
    default:
      return false;
  }
}

void Timeline::keyPressEvent(QKeyEvent* event) {
  if (!handleKey(event->key(), event->modifiers())) QWidget::keyPressEvent(event);
}

QString Timeline::frameText() const {
  if (frames_ == 0) return tr("no frames");
  return tr("frame %1 / %2   %3 s").arg(frame_).arg(frames_ - 1).arg(timeSeconds(), 0, 'f', 2);
}

void Timeline::updateControls() {
  const bool any = frames_ > 0;
  for (QWidget* w : std::initializer_list<QWidget*>{back10_, back1_, play_button_, forward1_,
                                                    forward10_, slider_})
    w->setEnabled(any);
  play_button_->setText(playing() ? tr("Pause") : tr("Play"));
  label_->setText(frameText());
}

}  // namespace pairlab::studio
