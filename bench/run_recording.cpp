#include "bench/run_recording.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "bench/mcap_writer.hpp"
#include "bench/version.hpp"
#include "firmware_iface/can_frame.hpp"

namespace hil::bench {
namespace {

// An integer as one ("3", "19973"); anything else as the shortest text of its float, which is
// what the plant's truth is and more digits than a decoded signal has ("-29.2", never
// "-29.200000000000003"), and the fastest to print; nothing for NaN (no value yet).
void number(std::string& out, double v) {
  if (!std::isfinite(v)) return;
  char b[32];
  const auto whole = static_cast<std::int64_t>(v);
  const auto r = static_cast<double>(whole) == v && std::abs(v) < 0x1p53 ? std::to_chars(b, b + sizeof b, whole)
                                                                         : std::to_chars(b, b + sizeof b, static_cast<float>(v));
  out.append(b, r.ptr);
}

// A cell: its DBC value name where the column has a table and the value is in it.
const std::string* valueName(const SignalColumn& c, double v) {
  if (c.value_names.empty() || !std::isfinite(v)) return nullptr;
  const auto it = c.value_names.find(std::llround(v));
  return it == c.value_names.end() ? nullptr : &it->second;
}

// The fault windows open at t, by name, separated by blanks.
std::string activeFaults(const std::vector<faults::AppliedWindow>& windows, SimTime t) {
  std::string s;
  for (const faults::AppliedWindow& w : windows)
    if (w.opened <= t && t < w.closed) s += (s.empty() ? "" : " ") + w.fault;
  return s;
}

std::uint64_t ns(SimTime t) { return static_cast<std::uint64_t>(std::max<std::int64_t>(t.count(), 0)) * 1000u; }
std::uint64_t ns(double seconds) { return static_cast<std::uint64_t>(std::llround(std::max(seconds, 0.0) * 1e9)); }

void stamp(std::string& j, std::uint64_t t_ns) {
  j += "{\"sec\":" + std::to_string(t_ns / 1'000'000'000u) + ",\"nsec\":" + std::to_string(t_ns % 1'000'000'000u) + "}";
}

void jsonString(std::string& j, std::string_view s) {
  j += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') j += '\\', j += c;
    else if (static_cast<unsigned char>(c) < 0x20) j += ' ';
    else j += c;
  }
  j += '"';
}

void point(std::string& j, double x, double y, double z) {
  j += "{\"x\":";
  number(j, x);
  j += ",\"y\":";
  number(j, y);
  j += ",\"z\":";
  number(j, z);
  j += '}';
}

// A pose in the arena's frame: a position and a rotation of `heading` about z.
void pose(std::string& j, double x, double y, double heading, double z = 0.0) {
  j += "{\"position\":";
  point(j, x, y, z);
  j += ",\"orientation\":{\"x\":0,\"y\":0,\"z\":";
  number(j, std::sin(heading / 2));
  j += ",\"w\":";
  number(j, std::cos(heading / 2));
  j += "}}";
}

std::string poseInFrame(std::uint64_t t_ns, double x, double y, double heading) {
  std::string j = "{\"timestamp\":";
  stamp(j, t_ns);
  j += ",\"frame_id\":\"arena\",\"pose\":";
  pose(j, x, y, heading);
  return j + '}';
}

// JSON Schemas of the messages, written from Foxglove's documented field lists (only the fields
// the bench fills are required). Foxglove recognises the well-known ones by name.
constexpr const char* kTime = R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})";
constexpr const char* kVector3 = R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})";
constexpr const char* kColor = R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}}})";
std::string poseSchema() {
  return std::string(R"({"type":"object","properties":{"position":)") + kVector3 +
         R"(,"orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}}}})";
}
std::string poseInFrameSchema() {
  return std::string(R"({"title":"foxglove.PoseInFrame","type":"object","properties":{"timestamp":)") + kTime +
         R"(,"frame_id":{"type":"string"},"pose":)" + poseSchema() + "}}";
}
std::string logSchema() {
  return std::string(R"({"title":"foxglove.Log","type":"object","properties":{"timestamp":)") + kTime +
         R"(,"level":{"type":"integer","description":"0 unknown, 1 debug, 2 info, 3 warning, 4 error, 5 fatal"},)"
         R"("message":{"type":"string"},"name":{"type":"string"},"file":{"type":"string"},"line":{"type":"integer"}}})";
}
std::string sceneUpdateSchema() {
  const std::string primitive = std::string(R"({"type":"object","properties":{"pose":)") + poseSchema() + R"(,"size":)" + kVector3 +
                                R"(,"color":)" + kColor + "}}";
  const std::string line = std::string(R"({"type":"object","properties":{"type":{"type":"integer","description":"0 strip, 1 loop, 2 list"},"pose":)") +
                           poseSchema() + R"(,"thickness":{"type":"number"},"scale_invariant":{"type":"boolean"},"points":{"type":"array","items":)" +
                           kVector3 + R"(},"color":)" + kColor + "}}";
  const std::string any = R"({"type":"array"})";
  return std::string(R"({"title":"foxglove.SceneUpdate","type":"object","properties":{"deletions":)") + any +
         R"(,"entities":{"type":"array","items":{"type":"object","properties":{"timestamp":)" + kTime +
         R"(,"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":)" + kTime + R"(,"frame_locked":{"type":"boolean"},)" +
         R"("metadata":)" + any + R"(,"arrows":)" + any + R"(,"cubes":{"type":"array","items":)" + primitive +
         R"(},"spheres":{"type":"array","items":)" + primitive + R"(},"cylinders":{"type":"array","items":)" + primitive +
         R"(},"lines":{"type":"array","items":)" + line + R"(},"triangles":)" + any + R"(,"texts":)" + any + R"(,"models":)" + any + "}}}}}";
}
constexpr const char* kCanFrameSchema =
    R"({"title":"hilbench.CanFrame","type":"object","required":["id","data"],"properties":{"id":{"type":"integer"},)"
    R"("extended":{"type":"boolean","default":false},"fd":{"type":"boolean","default":false},"rtr":{"type":"boolean","default":false},)"
    R"("data":{"type":"string","description":"the payload in hex"}}})";

// The /signals message: the columns nested by the dots in their names ("truth.wheel_left.speed"
// is {"truth":{"wheel_left":{"speed":…}}}), so that a plot names /signals.truth.wheel_left.speed.
struct Field {
  std::string key;
  int column = -1;  // a leaf: its column; else an object of `children`
  std::vector<Field> children;
};

Field fieldTree(const std::vector<SignalColumn>& columns) {
  Field root;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    Field* at = &root;
    std::string_view name = columns[c].name;
    for (std::size_t dot; (dot = name.find('.')) != std::string_view::npos; name.remove_prefix(dot + 1)) {
      const std::string_view key = name.substr(0, dot);
      auto it = std::find_if(at->children.begin(), at->children.end(), [&](const Field& f) { return f.key == key && f.column < 0; });
      if (it == at->children.end()) it = at->children.insert(at->children.end(), Field{std::string(key), -1, {}});
      at = &*it;
    }
    at->children.push_back(Field{std::string(name), static_cast<int>(c), {}});
  }
  return root;
}

void fieldSchema(std::string& j, const Field& f, const std::vector<SignalColumn>& columns) {
  if (f.column >= 0) {
    const SignalColumn& c = columns[static_cast<std::size_t>(f.column)];
    j += c.value_names.empty() ? R"({"type":["number","null"])" : R"({"type":["string","null"])";
    j += c.unit.empty() ? "}" : R"(,"description":")" + c.unit + "\"}";
    return;
  }
  j += R"({"type":"object","properties":{)";
  for (std::size_t i = 0; i < f.children.size(); ++i) {
    if (i) j += ',';
    jsonString(j, f.children[i].key);
    j += ':';
    fieldSchema(j, f.children[i], columns);
  }
  j += "}}";
}

void fieldValue(std::string& j, const Field& f, const SignalRecording& rec, std::size_t row) {
  if (f.column >= 0) {
    const double v = rec.at(row, static_cast<std::size_t>(f.column));
    if (const std::string* name = valueName(rec.columns[static_cast<std::size_t>(f.column)], v)) jsonString(j, *name);
    else if (std::isfinite(v)) number(j, v);
    else j += "null";
    return;
  }
  j += '{';
  for (std::size_t i = 0; i < f.children.size(); ++i) {
    if (i) j += ',';
    jsonString(j, f.children[i].key);
    j += ':';
    fieldValue(j, f.children[i], rec, row);
  }
  j += '}';
}

}  // namespace

std::string signalsCsv(const SignalRecording& rec, const std::vector<faults::AppliedWindow>& windows) {
  std::string out;
  for (const SignalColumn& c : rec.columns) out += c.name + (c.unit.empty() ? "" : " [" + c.unit + "]") + ",";
  out += "faults\n";
  out.reserve(rec.cells.size() * 8);
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    for (std::size_t col = 0; col < rec.columns.size(); ++col) {
      const double v = rec.at(row, col);
      if (const std::string* name = valueName(rec.columns[col], v)) out += *name;
      else number(out, v);
      out += ',';
    }
    out += activeFaults(windows, SimTime::us(std::llround(rec.at(row, 0) * 1e6)));
    out += '\n';
  }
  return out;
}

namespace {

// A message of the file: its JSON in an arena shared by all (one allocation, not 300 000).
struct Timed {
  std::uint64_t t_ns;
  std::uint16_t channel;
  std::size_t at, size;  // in the arena
};

std::string color(double r, double g, double b, double a) {
  std::string j = "{\"r\":";
  for (const auto& [key, v] : {std::pair{"", r}, {",\"g\":", g}, {",\"b\":", b}, {",\"a\":", a}}) {
    j += key;
    number(j, v);
  }
  return j + '}';
}

// One primitive of a SceneEntity: a cube or sphere or cylinder of `size` at a pose.
std::string primitive(double x, double y, double z, double heading, double sx, double sy, double sz, const std::string& rgba) {
  std::string j = "{\"pose\":";
  pose(j, x, y, heading, z);
  j += ",\"size\":";
  point(j, sx, sy, sz);
  return j + ",\"color\":" + rgba + "}";
}

std::string entity(std::uint64_t t_ns, const char* id, const std::string& cubes, const std::string& spheres,
                   const std::string& cylinders, const std::string& lines) {
  std::string j = "{\"timestamp\":";
  stamp(j, t_ns);
  j += ",\"frame_id\":\"arena\",\"id\":\"";
  j += id;
  j += "\",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":false,\"metadata\":[],\"arrows\":[],\"cubes\":[" + cubes +
       "],\"spheres\":[" + spheres + "],\"cylinders\":[" + cylinders + "],\"lines\":[" + lines +
       "],\"triangles\":[],\"texts\":[],\"models\":[]}";
  return j;
}

std::string sceneUpdate(const std::string& entities) { return "{\"deletions\":[],\"entities\":[" + entities + "]}"; }

// The arena once (lifetime 0: for ever): its walls, the clearing bin and the obstacles.
std::string arenaEntity(const plant::ArenaDef& a) {
  const double hx = a.size_x / 2, hy = a.size_y / 2;
  std::string walls = "{\"type\":1,\"pose\":";
  pose(walls, 0, 0, 0);
  walls += ",\"thickness\":0.05,\"scale_invariant\":false,\"points\":[";
  for (const auto& [x, y] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
    point(walls, x, y, 0);
    walls += x == -hx && y == hy ? "" : ",";
  }
  walls += "],\"color\":" + color(0.3, 0.3, 0.3, 1) + ",\"colors\":[],\"indices\":[]}";
  std::string cubes, cylinders = primitive(0, 0, 0, 0, 2 * a.bin_radius, 2 * a.bin_radius, 0.01, color(0.2, 0.6, 0.2, 0.3));
  for (const plant::ObstacleDef& o : a.obstacles) {
    const std::string grey = color(0.45, 0.3, 0.2, 1);
    if (o.shape == plant::ObstacleDef::Shape::Circle)
      cylinders += "," + primitive(o.position.x(), o.position.y(), 0.2, 0, 2 * o.radius, 2 * o.radius, 0.4, grey);
    else
      cubes += (cubes.empty() ? "" : ",") + primitive(o.position.x(), o.position.y(), 0.2, o.angle, 2 * o.half_extents.x(),
                                                      2 * o.half_extents.y(), 0.4, grey);
  }
  return entity(0, "arena", cubes, "", cylinders, walls);
}

// The row of `rec` at or before `t` (rows are in time order).
std::size_t rowAt(const SignalRecording& rec, double t) {
  std::size_t lo = 0, hi = rec.rows();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rec.at(mid, 0) <= t ? lo : hi) = mid;
  }
  return lo;
}

// {"id":256,"data":"00FF"} plus "extended", "fd" and "rtr" when true: the time is the message's
// log time, and a paper_16_balls run has 280 000 frames (each byte here costs 0.3 MB to write).
void canJson(std::string& j, const RecordedFrame& f, const std::vector<std::uint8_t>& bytes) {
  char b[16];
  j += "{\"id\":";
  j.append(b, std::to_chars(b, b + sizeof b, f.id).ptr);
  if (f.extended) j += ",\"extended\":true";
  if (f.fd) j += ",\"fd\":true";
  if (f.rtr) j += ",\"rtr\":true";
  j += ",\"data\":\"";
  fwif::appendHex(j, std::span(bytes).subspan(f.data_at, f.len));
  j += "\"}";
}

}  // namespace

std::string runMcap(const SignalRecording& rec, const RunResult& r, const plant::PlantDef& plant) {
  McapWriter mcap("hilbench " + std::string(kBenchVersion));
  const std::uint16_t pose_schema = mcap.addSchema("foxglove.PoseInFrame", "jsonschema", poseInFrameSchema());
  const std::uint16_t truth_pose = mcap.addChannel(pose_schema, "/truth/pose", "json");
  const std::uint16_t firmware_pose = mcap.addChannel(pose_schema, "/firmware/pose", "json");
  const std::uint16_t scene = mcap.addChannel(mcap.addSchema("foxglove.SceneUpdate", "jsonschema", sceneUpdateSchema()), "/scene", "json");
  const std::uint16_t evidence = mcap.addChannel(mcap.addSchema("foxglove.Log", "jsonschema", logSchema()), "/evidence", "json");
  const Field tree = fieldTree(rec.columns);
  std::string tree_schema;
  fieldSchema(tree_schema, tree, rec.columns);
  tree_schema.insert(tree_schema.size() - 2, R"(,"faults":{"type":"string","description":"the fault windows open, by name"})");
  const std::string signals_schema = R"({"title":"hilbench.Signals",)" + tree_schema.substr(1);
  const std::uint16_t signals = mcap.addChannel(mcap.addSchema("hilbench.Signals", "jsonschema", signals_schema), "/signals", "json");
  const std::uint16_t can_schema = mcap.addSchema("hilbench.CanFrame", "jsonschema", kCanFrameSchema);
  const std::uint16_t can_in = mcap.addChannel(can_schema, "/can/to_firmware", "json");
  const std::uint16_t can_out = mcap.addChannel(can_schema, "/can/from_firmware", "json");

  std::vector<Timed> messages;
  messages.reserve(rec.rows() * 3 + rec.frames.size() + rec.floor.size());
  std::string arena;
  arena.reserve(rec.frames.size() * 40 + rec.rows() * 1500);
  const auto add = [&](std::uint64_t t, std::uint16_t channel, std::string_view json) {
    messages.push_back({t, channel, arena.size(), json.size()});
    arena += json;
  };
  const auto column = [&](std::string_view name) {
    const auto it = std::find_if(rec.columns.begin(), rec.columns.end(), [&](const SignalColumn& c) { return c.name == name; });
    return it == rec.columns.end() ? rec.columns.size() : static_cast<std::size_t>(it - rec.columns.begin());
  };
  const std::size_t tx = column("truth.x"), ty = column("truth.y"), th = column("truth.heading");
  const std::size_t ex = column("pose.x"), ey = column("pose.y"), eh = column("pose.heading");
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    const std::uint64_t t = ns(rec.at(row, 0));
    add(t, truth_pose, poseInFrame(t, rec.at(row, tx), rec.at(row, ty), rec.at(row, th)));
    if (ex < rec.columns.size() && std::isfinite(rec.at(row, ex)))
      add(t, firmware_pose, poseInFrame(t, rec.at(row, ex), rec.at(row, ey), rec.at(row, eh)));
    std::string j;
    fieldValue(j, tree, rec, row);
    j.back() = ',';  // and the faults, as signals.csv has them
    j += "\"faults\":";
    jsonString(j, activeFaults(r.fault_windows, SimTime::us(std::llround(rec.at(row, 0) * 1e6))));
    j += '}';
    add(t, signals, j);
  }
  add(0, scene, sceneUpdate(arenaEntity(plant.arena)));
  const std::string white = color(0.95, 0.95, 0.9, 1), blue = color(0.2, 0.4, 0.9, 0.8);
  for (const FloorSnapshot& f : rec.floor) {
    const std::uint64_t t = ns(f.t);
    std::string balls;
    for (const Eigen::Vector2d& b : f.balls)
      balls += (balls.empty() ? "" : ",") + primitive(b.x(), b.y(), plant.ball.radius, 0, 2 * plant.ball.radius, 2 * plant.ball.radius,
                                                      2 * plant.ball.radius, white);
    std::string robot;
    if (rec.rows() > 0) {
      const std::size_t row = rowAt(rec, f.t.toSeconds());
      robot = primitive(rec.at(row, tx), rec.at(row, ty), 0.1, rec.at(row, th), plant.chassis.length, plant.chassis.width, 0.2, blue);
    }
    add(t, scene, sceneUpdate(entity(t, "balls", "", balls, "", "") + "," + entity(t, "robot", robot, "", "", "")));
  }
  for (const CheckResult& c : r.checks)
    for (const Evidence& e : c.evidence) {
      std::string j = "{\"timestamp\":";
      stamp(j, ns(e.t));
      j += ",\"level\":" + std::string(c.failed() && !e.excused ? "4" : c.status == CheckStatus::Inconclusive ? "3" : "2") + ",\"message\":";
      jsonString(j, e.what + (e.frame.empty() ? "" : "  [" + e.frame + "]"));
      j += ",\"name\":";
      jsonString(j, c.name);
      j += ",\"file\":\"\",\"line\":0}";
      add(ns(e.t), evidence, std::move(j));
    }
  for (const faults::AppliedWindow& w : r.fault_windows)
    for (const auto& [at, what] : {std::pair{w.opened, "opened"}, {w.closed, "closed"}}) {
      if (at == SimTime::max()) continue;
      std::string j = "{\"timestamp\":";
      stamp(j, ns(at));
      j += ",\"level\":3,\"message\":";
      jsonString(j, "fault " + w.fault + " " + what);
      j += ",\"name\":\"faults\",\"file\":\"\",\"line\":0}";
      add(ns(at), evidence, std::move(j));
    }
  for (const RecordedFrame& f : rec.frames) {
    const std::size_t at = arena.size();
    canJson(arena, f, rec.frame_bytes);
    messages.push_back({ns(f.t), f.to_firmware ? can_in : can_out, at, arena.size() - at});
  }
  std::stable_sort(messages.begin(), messages.end(), [](const Timed& a, const Timed& b) { return a.t_ns < b.t_ns; });
  for (const Timed& m : messages) mcap.message(m.channel, m.t_ns, std::string_view(arena).substr(m.at, m.size));
  return mcap.finish();
}

}  // namespace hil::bench
