#include "app/studio/skeleton_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace pairlab::studio {
namespace {

constexpr double kGridStepM = 0.5;
constexpr double kGridHalfExtentM = 3.0;
constexpr double kGridSegmentM = 0.25;  // lines are cut so parts behind the camera drop out
constexpr double kBoneWidthM = 0.035;
constexpr double kJointRadiusM = 0.022;
constexpr double kLabelAboveHeadM = 0.18;
const QColor kBackground(250, 250, 248);
const QColor kGridColor(200, 200, 196);

Eigen::Vector3d column(const Pose& pose, int joint) {
  return pose.position.col(joint).cast<double>();
}

bool poseFits(const Layout& layout, const Pose& pose) {
  return pose.joint_count() == layout.joint_count() && pose.position.cols() == pose.joint_count();
}

std::optional<Eigen::Vector3d> centroid(const Pose& pose) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (!pose.known(j)) continue;
    sum += column(pose, j);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

// The joint to put the label over: the head if the layout names one, else the highest known.
int labelJoint(const Layout& layout, const Pose& pose) {
  const int head = layout.index_of("Head");
  if (head >= 0 && pose.known(head)) return head;
  int best = -1;
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (pose.known(j) && (best < 0 || pose.position(1, j) > pose.position(1, best))) best = j;
  }
  return best;
}

QColor inferredColor(QColor color) {
  QColor light = color.lighter(150);
  light.setAlpha(150);
  return light;
}

}  // namespace

SkeletonView::SkeletonView(QWidget* parent) : QWidget(parent), layout_(&kinect_v2_layout()) {
  setFocusPolicy(Qt::ClickFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  resetView();
}

QColor SkeletonView::color(Set set, Person person) {
  static const QColor colors[2][2] = {{QColor(31, 119, 180), QColor(255, 127, 14)},
                                      {QColor(44, 160, 44), QColor(148, 103, 189)}};
  return colors[static_cast<int>(set)][static_cast<int>(person)];
}

void SkeletonView::setSkeletonLayout(const Layout& layout) {
  layout_ = &layout;
  update();
}

void SkeletonView::setPersons(const Pose& a, const Pose& b) {
  sets_[0] = PersonSet{a, b};
  update();
}

void SkeletonView::setSecondaryPersons(const Pose& a, const Pose& b) {
  sets_[1] = PersonSet{a, b};
  update();
}

void SkeletonView::clearSecondaryPersons() {
  sets_[1].reset();
  update();
}

void SkeletonView::clear() {
  sets_[0].reset();
  sets_[1].reset();
  update();
}

void SkeletonView::setLabels(Set set, const QString& a, const QString& b) {
  labels_[static_cast<int>(set)] = {a, b};
  update();
}

void SkeletonView::setFloorY(double y) {
  floor_y_ = y;
  update();
}

void SkeletonView::setCamera(const OrbitCamera& camera) {
  camera_ = camera;
  update();
  emit cameraChanged(camera_);
}

void SkeletonView::resetView() {
  OrbitCamera camera;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& set : sets_) {
    if (!set) continue;
    for (const Pose* pose : {&set->a, &set->b}) {
      if (auto c = centroid(*pose)) {
        sum += *c;
        ++n;
      }
    }
  }
  if (n > 0) camera.target = sum / n;
  // A little from the side and above: the pair stands side-on to the sensor, so straight from
  // the sensor the two bodies would hide each other.
  camera.yaw_rad = 0.55;
  camera.pitch_rad = 0.25;
  camera.distance_m = 3.6;
  setCamera(camera);
}

QImage SkeletonView::render(QSize size) const {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  QPainter painter(&image);
  paint(painter, size);
  return image;
}

void SkeletonView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  paint(painter, size());
}

std::optional<QPointF> SkeletonView::toScreen(const Eigen::Vector3d& p, QSize size) const {
  auto s = camera_.project(p, size.width(), size.height());
  if (!s) return std::nullopt;
  return QPointF(s->x, s->y);
}

void SkeletonView::paint(QPainter& painter, QSize size) const {
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(QRect(QPoint(0, 0), size), kBackground);
  paintFloor(painter, size);

  struct Figure {
    const Pose* pose;
    QColor color;
    QString label;
    double depth;
  };
  std::vector<Figure> figures;
  for (int s = 0; s < 2; ++s) {
    if (!sets_[s]) continue;
    const Pose* poses[2] = {&sets_[s]->a, &sets_[s]->b};
    for (int p = 0; p < 2; ++p) {
      if (!poseFits(*layout_, *poses[p])) continue;
      auto c = centroid(*poses[p]);
      if (!c) continue;
      auto sp = camera_.project(*c, size.width(), size.height());
      figures.push_back({poses[p], color(static_cast<Set>(s), static_cast<Person>(p)),
                         labels_[s][p], sp ? sp->depth : 0.0});
    }
  }
  // Far to near, so the nearer person covers the farther one.
  std::stable_sort(figures.begin(), figures.end(),
                   [](const Figure& x, const Figure& y) { return x.depth > y.depth; });
  for (const Figure& f : figures) paintPerson(painter, size, *f.pose, f.color, f.label);

  if (figures.empty()) {
    painter.setPen(QColor(120, 120, 120));
    painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("No skeleton to show"));
  }
}

void SkeletonView::paintFloor(QPainter& painter, QSize size) const {
  const double cx = std::round(camera_.target.x() / kGridStepM) * kGridStepM;
  const double cz = std::round(camera_.target.z() / kGridStepM) * kGridStepM;
  QPen pen(kGridColor, 1.0);
  painter.setPen(pen);
  const int lines = static_cast<int>(std::round(2 * kGridHalfExtentM / kGridStepM));
  const int segments = static_cast<int>(std::round(2 * kGridHalfExtentM / kGridSegmentM));
  for (int i = 0; i <= lines; ++i) {
    const double offset = -kGridHalfExtentM + i * kGridStepM;
    for (int k = 0; k < segments; ++k) {
      const double t0 = -kGridHalfExtentM + k * kGridSegmentM;
      const double t1 = t0 + kGridSegmentM;
      // One line along z at x = cx + offset, one along x at z = cz + offset.
      const std::pair<Eigen::Vector3d, Eigen::Vector3d> pieces[2] = {
          {{cx + offset, floor_y_, cz + t0}, {cx + offset, floor_y_, cz + t1}},
          {{cx + t0, floor_y_, cz + offset}, {cx + t1, floor_y_, cz + offset}}};
      for (const auto& [from, to] : pieces) {
        auto p0 = toScreen(from, size);
        auto p1 = toScreen(to, size);
        if (p0 && p1) painter.drawLine(*p0, *p1);
      }
    }
  }
  // The sensor itself, at the origin of camera space.
  if (auto s = toScreen(Eigen::Vector3d::Zero(), size)) {
    painter.setPen(QColor(90, 90, 90));
    painter.setBrush(QColor(60, 60, 60));
    painter.drawRect(QRectF(s->x() - 8, s->y() - 3, 16, 6));
    painter.drawText(QPointF(s->x() - 18, s->y() - 8), tr("sensor"));
  }
}

void SkeletonView::paintPerson(QPainter& painter, QSize size, const Pose& pose, QColor color,
                               const QString& label) const {
  const double focal = 0.5 * size.height() / std::tan(0.5 * camera_.fov_y_rad);
  auto width_at = [&](double depth, double metres) {
    return std::max(1.5, focal * metres / std::max(depth, OrbitCamera::kNearM));
  };
  for (const auto& [parent, child] : layout_->bones()) {
    if (!pose.known(parent) || !pose.known(child)) continue;
    auto p0 = camera_.project(column(pose, parent), size.width(), size.height());
    auto p1 = camera_.project(column(pose, child), size.width(), size.height());
    if (!p0 || !p1) continue;
    const bool inferred =
        pose.state[parent] == JointState::Inferred || pose.state[child] == JointState::Inferred;
    QPen pen(inferred ? inferredColor(color) : color,
             width_at(0.5 * (p0->depth + p1->depth), kBoneWidthM), Qt::SolidLine, Qt::RoundCap);
    painter.setPen(pen);
    painter.drawLine(QPointF(p0->x, p0->y), QPointF(p1->x, p1->y));
  }
  painter.setPen(Qt::NoPen);
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (!pose.known(j)) continue;
    auto p = camera_.project(column(pose, j), size.width(), size.height());
    if (!p) continue;
    const QColor fill =
        pose.state[j] == JointState::Inferred ? inferredColor(color) : color.darker(125);
    painter.setBrush(fill);
    const double r = width_at(p->depth, kJointRadiusM);
    painter.drawEllipse(QPointF(p->x, p->y), r, r);
  }
  const int head = labelJoint(*layout_, pose);
  if (head < 0 || label.isEmpty()) return;
  Eigen::Vector3d above = column(pose, head);
  above.y() += kLabelAboveHeadM;
  if (auto p = toScreen(above, size)) {
    QFont font = painter.font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 1.3);
    painter.setFont(font);
    const QRectF box(p->x() - 30, p->y() - 12, 60, 24);
    painter.setPen(color.darker(130));
    painter.drawText(box, Qt::AlignCenter, label);
  }
}

void SkeletonView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position();
}

void SkeletonView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return;
  const QPointF delta = event->position() - last_mouse_;
  last_mouse_ = event->position();
  OrbitCamera camera = camera_;
  camera.orbit(delta.x(), delta.y());
  setCamera(camera);
}

void SkeletonView::mouseDoubleClickEvent(QMouseEvent*) {
  resetView();
}

void SkeletonView::wheelEvent(QWheelEvent* event) {
  OrbitCamera camera = camera_;
  camera.zoom(event->angleDelta().y() / 120.0);
  setCamera(camera);
  event->accept();
}

void SkeletonView::keyPressEvent(QKeyEvent* event) {
  OrbitCamera camera = camera_;
  switch (event->key()) {
    case Qt::Key_R:
      resetView();
      return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      camera.zoom(1.0);
      break;
    case Qt::Key_Minus:
      camera.zoom(-1.0);
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  setCamera(camera);
}

}  // namespace pairlab::studio
