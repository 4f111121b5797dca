// The hand-to-hand distance of a take over time, with the annotated contact frame as a red
// marker the user drags, the suggested contact as a grey dashed line, the trim range as two
// green handles (dragged too) and the current frame as a thin line; axes with the frame
// number below and the distance in metres on the left (ticks at 1, 2 or 5 x 10^n). Painted
// with QPainter.
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

namespace pairlab::studio {

class DistancePlot : public QWidget {
  Q_OBJECT
 public:
  enum class Handle { None, Contact, TrimStart, TrimEnd };

  explicit DistancePlot(QWidget* parent = nullptr);

  // Metres per frame (NaN where unknown).
  void setDistances(std::vector<double> distance_m);
  void setContact(std::optional<int> frame);
  void setSuggestedContact(std::optional<int> frame);
  void setTrim(std::optional<int> start, std::optional<int> end);
  void setCurrentFrame(int frame);

  std::optional<int> contact() const { return contact_; }
  int frameCount() const { return static_cast<int>(distance_.size()); }
  // x of a frame in widget coordinates, and the frame nearest to an x (tests, mouse).
  int frameX(int frame) const;
  int frameAt(int x) const;

  // Tick values for an axis from 0 to `range` with at most `max_ticks` steps of 1, 2 or 5 x 10^n
  // (at least `min_step`: frames tick at whole numbers).
  static std::vector<double> ticks(double range, int max_ticks, double min_step = 0.0);

  QSize sizeHint() const override { return {480, 120}; }
  QSize minimumSizeHint() const override { return {160, 80}; }

 signals:
  // When the user lets go of a dragged marker.
  void contactDragged(int frame);
  void trimStartDragged(int frame);
  void trimEndDragged(int frame);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  Handle handleAt(int x) const;

  std::vector<double> distance_;
  std::optional<int> contact_;
  std::optional<int> suggested_;
  std::optional<int> trim_start_;
  std::optional<int> trim_end_;
  int current_ = 0;
  Handle dragging_ = Handle::None;
  int drag_frame_ = 0;
};

}  // namespace pairlab::studio
