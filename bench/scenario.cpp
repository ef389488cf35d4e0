#include "bench/scenario.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "bench/yaml_reader.hpp"
#include "common/error.hpp"
#include "common/hash.hpp"

namespace hil::bench {
namespace {

void readRate(const YamlMap& m, sensors::RateDef& r) {
  m.read("rate_hz", r.rate_hz);
  m.read("latency", r.latency);
  m.read("phase", r.phase);
}

void readArena(const YamlMap& m, plant::ArenaDef& a) {
  m.allow({"size", "bin_radius", "wall_restitution", "wall_friction", "obstacles"});
  Eigen::Vector2d size{a.size_x, a.size_y};
  m.read("size", size);
  a.size_x = size.x();
  a.size_y = size.y();
  m.read("bin_radius", a.bin_radius);
  m.read("wall_restitution", a.wall_restitution);
  m.read("wall_friction", a.wall_friction);
  if (!m.has("obstacles")) return;
  a.obstacles.clear();
  for (const YamlMap& o : m.maps("obstacles")) {
    o.allow({"circle", "box", "radius", "half_extents", "angle_deg"});
    plant::ObstacleDef d;
    if (o.has("circle") == o.has("box")) o.fail("circle", "an obstacle is either 'circle: [x, y]' or 'box: [x, y]'");
    d.shape = o.has("box") ? plant::ObstacleDef::Shape::Box : plant::ObstacleDef::Shape::Circle;
    o.read(o.has("box") ? "box" : "circle", d.position);
    o.read("radius", d.radius);
    o.read("half_extents", d.half_extents);
    o.readDegrees("angle_deg", d.angle);
    a.obstacles.push_back(d);
  }
}

void readPlant(const YamlMap& m, plant::PlantDef& p) {
  m.allow({"arena", "balls", "scatter", "start", "chassis", "motor", "collector", "storage", "serve", "ball"});
  readArena(m.child("arena"), p.arena);
  if (m.has("balls")) {
    p.balls.clear();
    for (const Eigen::Vector2d& b : m.points("balls")) p.balls.push_back({b, {0.0, 0.0}});
  }
  const YamlMap s = m.child("scatter");
  s.allow({"count", "wall_margin", "min_separation", "keep_out"});
  s.read("count", p.scatter.count);
  s.read("wall_margin", p.scatter.wall_margin);
  s.read("min_separation", p.scatter.min_separation);
  s.read("keep_out", p.scatter.keep_out);
  const YamlMap st = m.child("start");
  st.allow({"position", "heading_deg"});
  st.read("position", p.start.position);
  st.readDegrees("heading_deg", p.start.heading);
  const YamlMap c = m.child("chassis");
  c.allow({"length", "width", "mass", "wheel_radius", "track_width", "traction_mu", "slip", "command_timeout"});
  c.read("length", p.chassis.length);
  c.read("width", p.chassis.width);
  c.read("mass", p.chassis.mass);
  c.read("wheel_radius", p.chassis.wheel_radius);
  c.read("track_width", p.chassis.track_width);
  c.read("traction_mu", p.chassis.traction_mu);
  c.read("slip", p.chassis.slip);
  c.read("command_timeout", p.chassis.command_timeout);
  const YamlMap mo = m.child("motor");
  mo.allow({"max_speed_rpm", "max_accel_rpm_per_s", "time_constant"});
  mo.read("max_speed_rpm", p.chassis.motor.max_speed_rpm);
  mo.read("max_accel_rpm_per_s", p.chassis.motor.max_accel_rpm_per_s);
  mo.read("time_constant", p.chassis.motor.time_constant);
  const YamlMap co = m.child("collector");
  co.allow({"brush_width", "brush_reach", "transit_time"});
  co.read("brush_width", p.collector.brush_width);
  co.read("brush_reach", p.collector.brush_reach);
  co.read("transit_time", p.collector.transit_time);
  const YamlMap sg = m.child("storage");
  sg.allow({"track_capacity", "turntable_notches", "turntable_rpm", "roll_speed", "start_gap"});
  sg.read("track_capacity", p.storage.track_capacity);
  sg.read("turntable_notches", p.storage.turntable_notches);
  sg.read("turntable_rpm", p.storage.turntable_rpm);
  sg.read("roll_speed", p.storage.roll_speed);
  sg.read("start_gap", p.storage.start_gap);
  const YamlMap sv = m.child("serve");
  sv.allow({"rate", "launch_speed", "elevation_deg", "wheel_spinup"});
  sv.read("rate", p.serve.rate);
  sv.read("launch_speed", p.serve.launch_speed);
  sv.readDegrees("elevation_deg", p.serve.elevation);
  sv.read("wheel_spinup", p.serve.wheel_spinup);
  const YamlMap b = m.child("ball");
  b.allow({"radius", "mass", "restitution", "rolling_decel"});
  b.read("radius", p.ball.radius);
  b.read("mass", p.ball.mass);
  b.read("restitution", p.ball.restitution);
  b.read("rolling_decel", p.ball.rolling_decel);
}

void readSensors(const YamlMap& m, sensors::SensorSuiteDef& s) {
  m.allow({"camera", "gnss", "imu", "encoders", "start_laser", "end_laser"});
  const YamlMap cam = m.child("camera");
  cam.allow({"enabled", "rate_hz", "latency", "phase", "pixel_noise", "max_range", "miss_near", "miss_far", "ghost_rate",
             "max_detections"});
  cam.read("enabled", s.enabled.camera);
  readRate(cam, s.camera.rate);
  cam.read("pixel_noise", s.camera.pixel_noise);
  cam.read("max_range", s.camera.max_range);
  cam.read("miss_near", s.camera.miss_near);
  cam.read("miss_far", s.camera.miss_far);
  cam.read("ghost_rate", s.camera.ghost_rate);
  cam.read("max_detections", s.camera.max_detections);
  const YamlMap g = m.child("gnss");
  g.allow({"enabled", "rate_hz", "latency", "phase", "noise", "bias_sigma", "bias_tau", "origin"});
  g.read("enabled", s.enabled.gnss);
  readRate(g, s.gnss.rate);
  g.read("noise", s.gnss.noise);
  g.read("bias_sigma", s.gnss.bias_sigma);
  g.read("bias_tau", s.gnss.bias_tau);
  if (g.has("origin")) {
    Eigen::Vector2d o{s.gnss.origin.lat_deg, s.gnss.origin.lon_deg};
    g.read("origin", o);
    s.gnss.origin.lat_deg = o.x();
    s.gnss.origin.lon_deg = o.y();
  }
  const YamlMap i = m.child("imu");
  i.allow({"enabled", "rate_hz", "latency", "phase", "accel_noise", "gyro_noise", "gyro_bias_sigma", "heading_noise",
           "declination_deg"});
  i.read("enabled", s.enabled.imu);
  readRate(i, s.imu.rate);
  i.read("accel_noise", s.imu.accel_noise);
  i.read("gyro_noise", s.imu.gyro_noise);
  i.read("gyro_bias_sigma", s.imu.gyro_bias_sigma);
  i.read("heading_noise", s.imu.heading_noise);
  i.readDegrees("declination_deg", s.imu.declination);
  const YamlMap e = m.child("encoders");
  e.allow({"enabled", "rate_hz", "latency", "phase", "counts_per_rev"});
  e.read("enabled", s.enabled.encoders);
  readRate(e, s.encoders.rate);
  e.read("counts_per_rev", s.encoders.counts_per_rev);
  for (const char* which : {"start_laser", "end_laser"}) {
    const YamlMap l = m.child(which);
    const bool start = std::string(which) == "start_laser";
    sensors::LaserDef& d = start ? s.start_laser : s.end_laser;
    l.allow({"enabled", "rate_hz", "latency", "phase", "noise", "dropout_prob"});
    l.read("enabled", start ? s.enabled.start_laser : s.enabled.end_laser);
    readRate(l, d.rate);
    l.read("noise", d.noise);
    l.read("dropout_prob", d.dropout_prob);
  }
}

void readChecks(const YamlMap& m, ChecksDef& c) {
  m.allow({"commands", "cycles", "latency", "serve", "mission", "estimator", "safety", "loop_time", "protocol"});
  const YamlMap pr = m.child("protocol");
  pr.allow({"enabled", "max_bad_frames"});
  pr.read("enabled", c.protocol.enabled);
  pr.read("max_bad_frames", c.protocol.max_bad_frames);
  const YamlMap cmd = m.child("commands");
  cmd.allow({"enabled", "max_rpm", "max_yaw_accel"});
  cmd.read("enabled", c.commands.enabled);
  cmd.read("max_rpm", c.commands.max_rpm);
  cmd.read("max_yaw_accel", c.commands.max_yaw_accel);
  const YamlMap cy = m.child("cycles");
  cy.allow({"enabled", "tolerance", "heartbeat_gap"});
  cy.read("enabled", c.cycles.enabled);
  cy.read("tolerance", c.cycles.tolerance);
  cy.read("heartbeat_gap", c.cycles.heartbeat_gap);
  const YamlMap la = m.child("latency");
  la.allow({"enabled", "max"});
  la.read("enabled", c.latency.enabled);
  la.read("max", c.latency.max);
  const YamlMap sv = m.child("serve");
  sv.allow({"enabled", "clearing_radius", "require_full", "max_duration", "empty_running", "resume_within"});
  sv.read("enabled", c.serve.enabled);
  sv.read("clearing_radius", c.serve.clearing_radius);
  sv.read("require_full", c.serve.require_full);
  sv.read("max_duration", c.serve.max_duration);
  sv.read("empty_running", c.serve.empty_running);
  sv.read("resume_within", c.serve.resume_within);
  const YamlMap mi = m.child("mission");
  mi.allow({"enabled", "collected", "cleared", "t_limit", "v0", "min_speed_rate"});
  mi.read("enabled", c.mission.enabled);
  mi.read("collected", c.mission.collected);
  mi.read("cleared", c.mission.cleared);
  mi.read("t_limit", c.mission.t_limit);
  mi.read("v0", c.mission.v0);
  mi.read("min_speed_rate", c.mission.min_speed_rate);
  const YamlMap es = m.child("estimator");
  es.allow({"enabled", "mean", "max"});
  es.read("enabled", c.estimator.enabled);
  es.read("mean", c.estimator.mean);
  es.read("max", c.estimator.max);
  const YamlMap sa = m.child("safety");
  sa.allow({"enabled", "max_collisions", "still_speed", "settle"});
  sa.read("enabled", c.safety.enabled);
  sa.read("max_collisions", c.safety.max_collisions);
  sa.read("still_speed", c.safety.still_speed);
  sa.read("settle", c.safety.settle);
  const YamlMap lt = m.child("loop_time");
  lt.allow({"enabled", "max_us", "max_overruns"});
  lt.read("enabled", c.loop_time.enabled);
  lt.read("max_us", c.loop_time.max_us);
  lt.read("max_overruns", c.loop_time.max_overruns);
}

void readFaults(const YamlMap& root, std::vector<faults::FaultDef>& out) {
  if (!root.has("faults")) return;
  out.clear();
  for (const YamlMap& m : root.maps("faults")) {
    m.allow({"name", "target", "mode", "at", "for", "every", "rate_per_s", "on", "nth", "magnitude", "probability", "delay",
             "period", "keep_every", "frame_id"});
    faults::FaultDef f;
    std::string target, mode, on;
    m.read("target", target);
    m.read("mode", mode);
    const auto t = faults::targetNamed(target);
    if (!t) m.fail("target", "unknown fault target '" + target + "' (camera, gnss, encoders, imu, start_laser, end_laser, "
                             "to_firmware, from_firmware, left_wheel, right_wheel, collector, serve, firmware)");
    const auto md = faults::modeNamed(mode);
    if (!md) m.fail("mode", "unknown fault mode '" + mode + "'");
    f.target = *t;
    f.mode = *md;
    if (!faults::supports(f.target, f.mode)) m.fail("mode", "'" + mode + "' is not a fault of '" + target + "'");
    m.read("name", f.name);
    m.read("at", f.schedule.at);
    m.read("for", f.schedule.duration);
    if (m.has("every")) {
      f.schedule.kind = faults::ScheduleDef::Kind::Periodic;
      m.read("every", f.schedule.period);
    }
    if (m.has("rate_per_s")) {
      f.schedule.kind = faults::ScheduleDef::Kind::Random;
      m.read("rate_per_s", f.schedule.rate_per_s);
    }
    if (m.has("on")) {
      f.schedule.kind = faults::ScheduleDef::Kind::OnEvent;
      m.read("on", on);
      if (on == "serve_start") f.schedule.event = faults::ScheduleDef::Event::ServeStart;
      else if (on == "ball_captured") f.schedule.event = faults::ScheduleDef::Event::BallCaptured;
      else if (on == "trip_start") f.schedule.event = faults::ScheduleDef::Event::TripStart;
      else m.fail("on", "expected serve_start, ball_captured or trip_start");
      m.read("nth", f.schedule.nth);
    }
    m.read("magnitude", f.magnitude);
    m.read("probability", f.probability);
    m.read("delay", f.delay);
    m.read("period", f.period);
    m.read("keep_every", f.keep_every);
    if (m.has("frame_id")) {
      int id = 0;
      m.read("frame_id", id);
      if (id < 0 || id > 0x1FFFFFFF) m.fail("frame_id", "must be a CAN identifier");
      f.frame_id = static_cast<std::uint32_t>(id);
    }
    try {
      f.validate(m.path("").substr(0, m.path("").size() - 1));
    } catch (const ConfigError& e) {
      throw ConfigError(m.file() + ": " + e.key(), std::string(e.what()).substr(e.key().size() + 2));
    }
    out.push_back(f);
  }
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), "cannot read the scenario file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), e.msg);
  }
}

void readInto(Scenario& s, const std::string& text, const std::string& file, const std::filesystem::path& dir, int depth,
              const std::shared_ptr<YamlMap::Marks>& marks) {
  if (depth > 8) throw ConfigError(file + ": extends", "more than 8 levels of 'extends' (a cycle?)");
  const YamlMap root(parseYaml(text, file), "", std::make_shared<const std::string>(file), marks);
  root.allow({"name", "description", "extends", "seed", "duration", "end_after_standby", "firmware", "link", "lockstep",
              "plant", "sensors", "checks", "faults"});
  if (root.has("extends")) {
    std::string base;
    root.read("extends", base);
    const std::filesystem::path path = dir / base;
    std::ifstream probe(path);
    if (!probe || !std::filesystem::is_regular_file(path)) root.fail("extends", "cannot read '" + path.string() + "'");
    readInto(s, readText(path), path.string(), path.parent_path(), depth + 1, marks);
  }
  s.files.push_back(file);
  Fnv1a h;
  h.u64(s.hash);
  h.str(text);
  s.hash = h.digest();
  root.read("name", s.name);
  root.read("description", s.description);
  root.read("seed", s.seed);
  root.read("duration", s.duration);
  root.read("end_after_standby", s.end_after_standby);
  if (root.has("firmware")) {
    std::string spec;
    root.read("firmware", spec);
    try {
      const std::string link = s.firmware.link;
      s.firmware = parseFirmwareSpec(spec);
      s.firmware.link = link;
    } catch (const ConfigError& e) {
      root.fail("firmware", std::string(e.what()).substr(e.key().size() + 2));
    }
  }
  root.read("link", s.firmware.link);
  const YamlMap ls = root.child("lockstep");
  ls.allow({"step_timeout"});
  SimTime timeout = SimTime::ms(s.loop.lockstep.step_timeout.count());
  ls.read("step_timeout", timeout);
  s.loop.lockstep.step_timeout = std::chrono::milliseconds(timeout.count() / 1000);
  readPlant(root.child("plant"), s.loop.plant);
  readSensors(root.child("sensors"), s.loop.sensors);
  readChecks(root.child("checks"), s.checks);
  readFaults(root, s.loop.faults);
}

}  // namespace

FirmwareSpec parseFirmwareSpec(const std::string& text) {
  FirmwareSpec f;
  if (text == "reference") return f;
  if (text.rfind("exec:", 0) == 0 && text.size() > 5) {
    f.kind = FirmwareSpec::Kind::Exec;
    f.command = text.substr(5);
    return f;
  }
  throw ConfigError("firmware", "expected 'reference' or 'exec:PATH [ARGS…]', got '" + text + "'");
}

void Scenario::validate() const {
  const Validator v("");
  v.check(duration > SimTime::zero(), "duration", "must be > 0");
  v.check(end_after_standby >= SimTime::zero(), "end_after_standby", "must be >= 0");
  v.check(loop.lockstep.step_timeout.count() > 0, "lockstep.step_timeout", "must be at least 1 ms");
  v.check(firmware.link == "unix" || firmware.link.rfind("unix?", 0) == 0 || firmware.link.find("://") != std::string::npos,
          "link", "expected 'unix', 'unix?spin_us=50' or a link URL such as socketcan://vcan0");
  checks.validate("checks");
  if (checks.safety.enabled)
    v.check(checks.safety.settle < end_after_standby, "checks.safety.settle",
            "must be shorter than end_after_standby, or motion after Standby is never checked");
  loop.plant.validate("plant");
  loop.sensors.validate("sensors");
}

Scenario parseScenario(std::string_view yaml, const std::string& file, const std::filesystem::path& dir) {
  Scenario s;
  const auto marks = std::make_shared<YamlMap::Marks>();
  try {
    readInto(s, std::string(yaml), file, dir, 0, marks);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp itself refuses, with its mark
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), e.msg);
  }
  try {
    s.validate();
  } catch (const ConfigError& e) {  // at the value's place in the file that set it, when known
    const std::string at = locate(*marks, e.key());
    throw ConfigError((at.empty() ? file : at) + ": " + e.key(), std::string(e.what()).substr(e.key().size() + 2));
  }
  if (s.name.empty()) s.name = std::filesystem::path(file).stem().string();
  s.loop.seed = s.seed;
  return s;
}

Scenario loadScenario(const std::filesystem::path& path) {
  return parseScenario(readText(path), path.string(), path.parent_path());
}

}  // namespace hil::bench
