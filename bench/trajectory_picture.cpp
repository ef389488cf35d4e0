#include "bench/trajectory_picture.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <png.h>

#include <opencv2/imgproc.hpp>

namespace hil::bench {
namespace {

constexpr double kMaxPixelsPerMetre = 80.0;
constexpr int kMaxSide = 1600;  // px: a 10 m field at 80 px/m; larger arenas are drawn smaller
constexpr int kMargin = 40;

struct Canvas {
  cv::Mat img;
  double half_x, half_y, scale;  // px per m
  cv::Point px(const Eigen::Vector2d& p) const {
    return {kMargin + static_cast<int>(std::lround((p.x() + half_x) * scale)),
            kMargin + static_cast<int>(std::lround((half_y - p.y()) * scale))};
  }
  int len(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * scale))); }
};

const cv::Scalar kWall(60, 60, 60), kBin(230, 230, 200), kBall(150, 150, 150), kTruth(200, 90, 20),
    kEstimate(0, 140, 255), kCapture(40, 160, 40), kServe(30, 30, 220), kFault(180, 40, 160), kText(40, 40, 40);

void path(Canvas& c, const std::vector<Eigen::Vector2d>& pts, const cv::Scalar& colour) {
  std::vector<cv::Point> p;
  for (const Eigen::Vector2d& q : pts) p.push_back(c.px(q));
  if (p.size() > 1) cv::polylines(c.img, p, false, colour, 2, cv::LINE_AA);
}

void legend(Canvas& c, int row, const cv::Scalar& colour, const char* what) {
  const cv::Point at(kMargin + 10, kMargin + 20 + 18 * row);
  cv::line(c.img, at + cv::Point(0, -5), at + cv::Point(18, -5), colour, 3);
  cv::putText(c.img, what, at + cv::Point(24, 0), cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
}

}  // namespace

void drawTrajectory(const plant::PlantDef& plant, const Trajectory& t, const std::filesystem::path& png) {
  Canvas c;
  c.half_x = 0.5 * plant.arena.size_x;
  c.half_y = 0.5 * plant.arena.size_y;
  c.scale = std::min(kMaxPixelsPerMetre, kMaxSide / std::max(plant.arena.size_x, plant.arena.size_y));
  c.img = cv::Mat(2 * kMargin + c.len(plant.arena.size_y), 2 * kMargin + c.len(plant.arena.size_x), CV_8UC3, cv::Scalar(255, 255, 255));
  cv::circle(c.img, c.px({0.0, 0.0}), c.len(plant.arena.bin_radius), kBin, cv::FILLED, cv::LINE_AA);
  cv::rectangle(c.img, c.px({-c.half_x, c.half_y}), c.px({c.half_x, -c.half_y}), kWall, 3);
  for (const plant::ObstacleDef& o : plant.arena.obstacles) {
    if (o.shape == plant::ObstacleDef::Shape::Circle) {
      cv::circle(c.img, c.px(o.position), c.len(o.radius), kWall, cv::FILLED, cv::LINE_AA);
      continue;
    }
    const double ca = std::cos(o.angle), sa = std::sin(o.angle);
    std::vector<cv::Point> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double x = sx * o.half_extents.x(), y = sy * o.half_extents.y();
      corners.push_back(c.px(o.position + Eigen::Vector2d{ca * x - sa * y, sa * x + ca * y}));
    }
    cv::fillConvexPoly(c.img, corners, kWall, cv::LINE_AA);
  }
  for (const Eigen::Vector2d& b : t.balls_at_start) cv::circle(c.img, c.px(b), 4, kBall, cv::FILLED, cv::LINE_AA);
  path(c, t.estimate, kEstimate);
  path(c, t.truth, kTruth);
  for (const Eigen::Vector2d& p : t.captures) cv::drawMarker(c.img, c.px(p), kCapture, cv::MARKER_CROSS, 12, 2);
  for (const Eigen::Vector2d& p : t.serve_starts) cv::drawMarker(c.img, c.px(p), kServe, cv::MARKER_SQUARE, 14, 2);
  for (const Eigen::Vector2d& p : t.fault_starts) cv::drawMarker(c.img, c.px(p), kFault, cv::MARKER_TRIANGLE_UP, 16, 2);
  const Eigen::Vector2d nose = t.final_position + 0.35 * Eigen::Vector2d{std::cos(t.final_heading), std::sin(t.final_heading)};
  cv::arrowedLine(c.img, c.px(t.final_position), c.px(nose), kTruth, 2, cv::LINE_AA, 0, 0.3);
  legend(c, 0, kTruth, "true path");
  legend(c, 1, kEstimate, "firmware's estimate");
  legend(c, 2, kCapture, "ball collected");
  legend(c, 3, kServe, "serve started");
  legend(c, 4, kBall, "balls at start");
  if (!t.fault_starts.empty()) legend(c, 5, kFault, "fault window opened");
  // libpng's simplified API, not OpenCV's imgcodecs: that module links GDAL and a hundred more
  // libraries, 0.1 s of start-up for every bench process (a campaign starts thousands).
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(c.img.cols);
  image.height = static_cast<png_uint_32>(c.img.rows);
  image.format = PNG_FORMAT_BGR;
  const bool ok = png_image_write_to_file(&image, png.string().c_str(), 0, c.img.data, static_cast<png_int_32>(c.img.step), nullptr) != 0;
  png_image_free(&image);
  if (!ok) throw std::runtime_error(png.string() + ": cannot write");
}

}  // namespace hil::bench
