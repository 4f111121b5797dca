// BVH export (bvh.h).
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "dataset/export_folder.h"
#include "dataset/output_file.h"
#include "dataset/plausibility.h"
#include "formats/bvh.h"
#include "formats/export_takes.h"

namespace pairlab::formats {
namespace {

constexpr double kCentimetres = 100.0;
constexpr float kEndSiteM = 0.03f;  // a stub beyond each leaf so importers draw its bone

using Rotation = Eigen::Matrix3f;

std::vector<std::vector<int>> children_of(const Layout& layout) {
  std::vector<std::vector<int>> children(static_cast<std::size_t>(layout.joint_count()));
  for (int j = 0; j < layout.joint_count(); ++j) {
    if (layout.parent[j] >= 0) children[static_cast<std::size_t>(layout.parent[j])].push_back(j);
  }
  return children;
}

bool fully_tracked(const Pose& pose) {
  for (int j = 0; j < pose.joint_count(); ++j) {
    if (!pose.known(j)) return false;
  }
  return true;
}

// Rest offsets: the median length of each bone along its direction in the rest frame.
std::vector<Eigen::Vector3f> rest_offsets(const Layout& layout,
                                          const std::vector<const Pose*>& poses) {
  const Pose* rest = nullptr;
  for (const Pose* p : poses) {
    if (fully_tracked(*p)) {
      rest = p;
      break;
    }
  }
  if (!rest) rest = poses.front();  // the best there is: unknown bones get a default length
  std::vector<Eigen::Vector3f> offsets(static_cast<std::size_t>(layout.joint_count()),
                                       Eigen::Vector3f::Zero());
  for (const auto& [parent, child] : layout.bones()) {
    std::vector<float> lengths;
    for (const Pose* p : poses) {
      if (p->known(parent) && p->known(child)) {
        lengths.push_back((p->position.col(child) - p->position.col(parent)).norm());
      }
    }
    float length = 0.1f;
    if (!lengths.empty()) {
      std::nth_element(lengths.begin(), lengths.begin() + static_cast<long>(lengths.size() / 2),
                       lengths.end());
      length = lengths[lengths.size() / 2];
    }
    Eigen::Vector3f direction = Eigen::Vector3f::UnitY();
    if (rest->known(parent) && rest->known(child)) {
      const Eigen::Vector3f v = rest->position.col(child) - rest->position.col(parent);
      if (v.norm() > 1e-6f) direction = v.normalized();
    }
    offsets[static_cast<std::size_t>(child)] = direction * length;
  }
  return offsets;
}

// The rotation that best maps the rest offsets onto the measured bones (Kabsch).
Rotation best_rotation(const std::vector<Eigen::Vector3f>& from,
                       const std::vector<Eigen::Vector3f>& to) {
  Eigen::Matrix3f h = Eigen::Matrix3f::Zero();
  for (std::size_t k = 0; k < from.size(); ++k) h += from[k] * to[k].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3f> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3f d = Eigen::Matrix3f::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

// BVH numbers are fixed-point; a value beyond what fits (a damaged coordinate of 1e25 m)
// or not a number at all is refused, never written as whatever was in the buffer.
void write_number(std::ostream& out, double v) {
  if (std::abs(v) < 5e-7) v = 0;  // no "-0" or 1e-12 noise in the file
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 6);
  if (ec != std::errc{} || !std::isfinite(v)) {
    throw StudyError("the value " + number_shown(v) +
                     " cannot be written as a BVH number (`pairlab check` finds stored values "
                     "no sensor gives)");
  }
  out.write(buffer, end - buffer);
}

void write_joint(std::ostream& out, const Layout& layout,
                 const std::vector<std::vector<int>>& children,
                 const std::vector<Eigen::Vector3f>& offsets, int joint, int depth) {
  const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  const bool root = joint == layout.root;
  out << indent << (root ? "ROOT " : "JOINT ") << layout.joints[static_cast<std::size_t>(joint)]
      << "\n"
      << indent << "{\n"
      << indent << "  OFFSET";
  const Eigen::Vector3f offset =
      root ? Eigen::Vector3f::Zero() : offsets[static_cast<std::size_t>(joint)];
  for (int c = 0; c < 3; ++c) {
    out << ' ';
    write_number(out, offset[c] * kCentimetres);
  }
  out << "\n"
      << indent << "  CHANNELS "
      << (root ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
               : "3 Zrotation Xrotation Yrotation")
      << "\n";
  const auto& kids = children[static_cast<std::size_t>(joint)];
  for (int child : kids) write_joint(out, layout, children, offsets, child, depth + 1);
  if (kids.empty()) {
    const Eigen::Vector3f tip = offset.norm() > 1e-6f
                                    ? Eigen::Vector3f(offset.normalized() * kEndSiteM)
                                    : Eigen::Vector3f(0, kEndSiteM, 0);
    out << indent << "  End Site\n" << indent << "  {\n" << indent << "    OFFSET";
    for (int c = 0; c < 3; ++c) {
      out << ' ';
      write_number(out, tip[c] * kCentimetres);
    }
    out << "\n" << indent << "  }\n";
  }
  out << indent << "}\n";
}

// Depth-first, as the hierarchy lists the joints: the order of the channels in MOTION.
void channel_order(const std::vector<std::vector<int>>& children, int joint,
                   std::vector<int>& out) {
  out.push_back(joint);
  for (int child : children[static_cast<std::size_t>(joint)]) channel_order(children, child, out);
}

}  // namespace

std::string bvh_text(const Layout& layout, const std::vector<Frame>& frames, bool person_a,
                     double fps) {
  std::vector<const Pose*> poses;
  for (const Frame& f : frames) {
    const Pose& p = person_a ? f.a : f.b;
    if (!p.absent()) poses.push_back(&p);
  }
  if (poses.empty()) return {};
  const int n = layout.joint_count();
  const auto children = children_of(layout);
  const auto offsets = rest_offsets(layout, poses);
  std::vector<int> order;
  channel_order(children, layout.root, order);

  std::ostringstream out;
  out << "HIERARCHY\n";
  write_joint(out, layout, children, offsets, layout.root, 0);
  out << "MOTION\nFrames: " << frames.size() << "\nFrame Time: ";
  write_number(out, 1.0 / fps);
  out << "\n";

  std::vector<Rotation> global(static_cast<std::size_t>(n), Rotation::Identity());
  Eigen::Vector3f root_position = poses.front()->position.col(layout.root);
  for (const Frame& f : frames) {
    const Pose& pose = person_a ? f.a : f.b;  // an absent person keeps the last values
    if (pose.known(layout.root)) root_position = pose.position.col(layout.root);
    for (int j : layout.order) {
      std::vector<Eigen::Vector3f> from, to;
      for (int child : children[static_cast<std::size_t>(j)]) {
        if (!pose.known(j) || !pose.known(child)) continue;
        from.push_back(offsets[static_cast<std::size_t>(child)]);
        to.push_back(pose.position.col(child) - pose.position.col(j));
      }
      Rotation& g = global[static_cast<std::size_t>(j)];
      if (from.size() >= 2) {
        g = best_rotation(from, to);
      } else if (from.size() == 1 && to[0].norm() > 1e-6f) {
        g = Eigen::Quaternionf::FromTwoVectors(g * from[0], to[0]).toRotationMatrix() * g;
      } else if (children[static_cast<std::size_t>(j)].empty() && layout.parent[j] >= 0) {
        g = global[static_cast<std::size_t>(layout.parent[j])];  // a leaf turns with its parent
      }
    }
    bool first = true;
    const auto put = [&](double v) {
      if (!first) out << ' ';
      first = false;
      write_number(out, v);
    };
    for (int c = 0; c < 3; ++c) put(root_position[c] * kCentimetres);
    for (int j : order) {
      const int p = layout.parent[j];
      const Rotation local = p < 0 ? global[static_cast<std::size_t>(j)]
                                   : Rotation(global[static_cast<std::size_t>(p)].transpose() *
                                              global[static_cast<std::size_t>(j)]);
      const Eigen::Vector3f zxy = local.eulerAngles(2, 0, 1) * static_cast<float>(180.0 / M_PI);
      for (int c = 0; c < 3; ++c) put(zxy[c]);
    }
    out << "\n";
  }
  return out.str();
}

BvhExportReport export_bvh(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& ids, const Progress& progress) {
  const std::vector<Take> takes = takes_to_export(study, ids);
  BvhExportReport report;
  write_export_folder(folder, {}, [&](const std::filesystem::path& out_folder) {
    std::set<std::string> names;
    for (const Take& t : takes) {
      const Layout& layout = layout_by_name(t.layout);
      const std::vector<Frame> frames = study.frames(t.id);
      std::string stem = file_stem(t);
      if (!names.insert(stem).second) stem += "-" + std::to_string(t.id);
      for (bool a : {true, false}) {
        std::string text;
        try {
          text = bvh_text(layout, frames, a, t.fps);
        } catch (const StudyError& e) {
          throw StudyError("take '" + t.key + "', person " + (a ? "A" : "B") + ": " + e.what());
        }
        if (text.empty()) {
          ++report.persons_absent;
          continue;
        }
        OutputFile out(out_folder / (stem + (a ? "_A.bvh" : "_B.bvh")));
        out.write(text);
        out.close();
        ++report.files;
      }
      ++report.takes;
      report_progress(progress, report.takes, static_cast<int>(takes.size()));
    }
  });
  return report;
}

}  // namespace pairlab::formats
