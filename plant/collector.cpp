#include "plant/collector.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include "common/error.hpp"
#include "plant/chassis.hpp"
#include "plant/fixture_tag.hpp"
#include "plant/length_scale.hpp"

namespace hil::plant {

void CollectorDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(brush_width > 0.0 && brush_width < 5.0, "brush_width", "must be in (0, 5) m", brush_width);
  v.check(brush_reach > 0.0 && brush_reach < 0.5, "brush_reach", "must be in (0, 0.5) m", brush_reach);
  v.check(transit_time >= SimTime::zero(), "transit_time", "must be >= 0", transit_time.toSeconds());
}

void Collector::attachBrush(b2Body& chassis, const ChassisDef& c) const {
  const double front = c.footprint_offset + 0.5 * c.length;
  b2PolygonShape box;
  box.SetAsBox(toB2(0.5 * def_.brush_reach), toB2(0.5 * def_.brush_width),
               b2Vec2(toB2(front + 0.5 * def_.brush_reach), 0.0f), 0.0f);
  b2FixtureDef fd;
  fd.shape = &box;
  fd.isSensor = true;
  fd.density = 0.0f;
  fd.userData.pointer = FixtureTag{FixtureKind::Brush, 0}.pack();
  chassis.CreateFixture(&fd);
}

void Collector::takeArrived(SimTime now, std::vector<BallId>& out) {
  while (!transit_.empty() && transit_.front().arrives <= now) {
    out.push_back(transit_.front().id);
    transit_.pop_front();
  }
}

}  // namespace hil::plant
