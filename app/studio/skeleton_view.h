// A 3D view of two-person skeletons in the sensor's camera space, painted with QPainter
// (perspective projection, no OpenGL, so it renders under the offscreen platform and into
// QImages for tests and screenshots).
//
// Shows up to two sets of a pair (A, B): the primary set (e.g. the recorded take) in blue/orange
// and an optional secondary set (e.g. a generated B, or the other clip of a comparison) in
// green/purple. Bones come from the Layout's parent list; NotTracked joints and the bones
// touching them are not drawn, Inferred ones are drawn lighter. A floor grid sits at floorY().
//
// Mouse: drag rotates, wheel zooms, double-click resets. Keys: R resets, +/- zoom.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <array>
#include <optional>

#include "app/studio/orbit_camera.h"
#include "dataset/layout.h"
#include "dataset/pose.h"

namespace pairlab::studio {

class SkeletonView : public QWidget {
  Q_OBJECT
 public:
  enum class Set { Primary = 0, Secondary = 1 };
  enum class Person { A = 0, B = 1 };

  explicit SkeletonView(QWidget* parent = nullptr);

  // The layout of every pose shown; poses with another joint count are ignored.
  void setSkeletonLayout(const Layout& layout);
  const Layout& skeletonLayout() const { return *layout_; }

  void setPersons(const Pose& a, const Pose& b);  // the primary set
  void setSecondaryPersons(const Pose& a, const Pose& b);
  void clearSecondaryPersons();
  void clear();  // nothing shown
  bool hasSecondaryPersons() const { return sets_[1].has_value(); }

  // Labels drawn above each person's head; defaults "A", "B" and "A'", "B'".
  void setLabels(Set set, const QString& a, const QString& b);
  static QColor color(Set set, Person person);

  // Floor height in camera space (default -1.0: a sensor 1 m above the floor).
  void setFloorY(double y);
  double floorY() const { return floor_y_; }

  const OrbitCamera& camera() const { return camera_; }
  void setCamera(const OrbitCamera& camera);  // emits cameraChanged
  // Looks at the persons shown (or the default target) from the sensor's side.
  void resetView();

  // Paints the current view into an image of `size` (same drawing as on screen).
  QImage render(QSize size) const;

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {200, 150}; }

 signals:
  // After every change of the camera by the user or setCamera: lets pages keep two views in sync.
  void cameraChanged(const OrbitCamera& camera);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct PersonSet {
    Pose a;
    Pose b;
  };
  void paint(QPainter& painter, QSize size) const;
  void paintFloor(QPainter& painter, QSize size) const;
  void paintPerson(QPainter& painter, QSize size, const Pose& pose, QColor color,
                   const QString& label) const;
  std::optional<QPointF> toScreen(const Eigen::Vector3d& p, QSize size) const;

  const Layout* layout_;
  std::array<std::optional<PersonSet>, 2> sets_;
  std::array<std::array<QString, 2>, 2> labels_{{{"A", "B"}, {"A'", "B'"}}};
  double floor_y_ = -1.0;
  OrbitCamera camera_;
  QPointF last_mouse_;
};

}  // namespace pairlab::studio
