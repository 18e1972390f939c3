#include "bus.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "forage/planning/memory_map.hpp"
#include "forage_msgs.h"

namespace forage::dds {

namespace {

using StateT = forage_msgs_msg_dds__RobotState_;
using VosT = forage_msgs_msg_dds__VirtualObstacles_;
using CellsT = forage_msgs_msg_dds__MapCells_;
using ClockT = forage_msgs_msg_dds__Clock_;
using StatusT = forage_msgs_msg_dds__RobotStatus_;

constexpr std::size_t kTakeBatch = 64;
constexpr std::uint32_t kVosPerSample = 64;     // the IDL's bounds
constexpr std::uint32_t kCellsPerSample = 1024;

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("Cyclone DDS: ") + what + ": " + dds_strretcode(-e));
  return e;
}

/// QoS as docs/dds.md gives them.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  Qos() = default;
  ~Qos() { dds_delete_qos(q); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
};

/// Poses: the newest matters, an old one is worth nothing.
void pose_qos(Qos& w, Qos& r, std::int32_t reader_depth) {
  dds_qset_reliability(w.q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(w.q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_reliability(r.q, DDS_RELIABILITY_BEST_EFFORT, 0);
  // The topic has no key (ROS 2 messages have none), so one reader instance holds every robot's
  // poses: the reader keeps a few per robot, and takes them all at every wake-up.
  dds_qset_history(r.q, DDS_HISTORY_KEEP_LAST, reader_depth);
}

/// What was learnt: every item counts, and a robot that joins late gets the ones before it.
void shared_qos(Qos& w, Qos& r, std::int32_t) {
  for (Qos* q : {&w, &r}) {
    dds_qset_reliability(q->q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_durability(q->q, DDS_DURABILITY_TRANSIENT_LOCAL);
  }
  dds_qset_history(w.q, DDS_HISTORY_KEEP_ALL, 0);
  // No resource limit: a full keep-all reader would hold back every writer's samples, the
  // honest ones too. What a reader holds is bounded by the gates (every writer's rate) times the
  // time between two takes, tens of milliseconds.
  dds_qset_history(r.q, DDS_HISTORY_KEEP_ALL, 0);
}

/// The clock and the statuses: the latest counts, and a late joiner needs it.
void latest_qos(Qos& w, Qos& r, std::int32_t reader_depth) {
  for (Qos* q : {&w, &r}) {
    dds_qset_reliability(q->q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_durability(q->q, DDS_DURABILITY_TRANSIENT_LOCAL);
  }
  dds_qset_history(w.q, DDS_HISTORY_KEEP_LAST, reader_depth);
  dds_qset_history(r.q, DDS_HISTORY_KEEP_LAST, reader_depth);
}

void copy_name(char* dst, std::size_t size, const std::string& name) {
  const std::size_t n = std::min(name.size(), size - 1);
  std::memcpy(dst, name.data(), n);
  dst[n] = '\0';
}

std_msgs_msg_dds__Header_ header(double t) {
  std_msgs_msg_dds__Header_ h{};
  const auto [sec, nsec] = to_stamp(t);
  h.stamp = {sec, nsec};
  copy_name(h.frame_id, sizeof h.frame_id, "map");
  return h;
}

bool finite(std::initializer_list<double> xs) {
  return std::all_of(xs.begin(), xs.end(), [](double x) { return std::isfinite(x); });
}

/// Takes every sample of a reader in batches, calling f(sample, info) on the valid ones.
template <class T, class F>
void take_all(dds_entity_t reader, F&& f) {
  void* buf[kTakeBatch];
  dds_sample_info_t info[kTakeBatch];
  for (;;) {
    std::fill(std::begin(buf), std::end(buf), nullptr);
    const dds_return_t n = dds_take(reader, buf, info, kTakeBatch, kTakeBatch);
    if (n <= 0) return;
    for (dds_return_t k = 0; k < n; ++k) {
      if (info[k].valid_data) f(*static_cast<const T*>(buf[k]), info[k]);
    }
    dds_return_loan(reader, buf, n);
    if (static_cast<std::size_t>(n) < kTakeBatch) return;
  }
}

/// The gate of a topic as its Cyclone filter: name and item count read from the sample.
template <class T>
bool gate_filter(const void* sample, const dds_sample_info_t* info, void* arg) {
  const T& m = *static_cast<const T*>(sample);
  std::size_t items = 1;
  const char* robot = nullptr;
  if constexpr (requires { m.items; }) items = m.items._length;
  if constexpr (requires { m.cells; }) items = m.cells._length;
  if constexpr (requires { m.robot; }) robot = m.robot;
  return static_cast<Gate*>(arg)->admit(robot, info->publication_handle, items);
}

template <class T>
void set_gate(dds_entity_t topic, Gate& gate) {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLE_SAMPLEINFO_ARG;
  filter.f.sample_sampleinfo_arg = &gate_filter<T>;
  filter.arg = &gate;
  check(dds_set_topic_filter_extended(topic, &filter), "set topic filter");
}

}  // namespace

std::pair<std::int32_t, std::uint32_t> to_stamp(double t) {
  const double sec = std::floor(t);
  auto nsec = static_cast<std::int64_t>(std::llround((t - sec) * 1e9));
  auto s = static_cast<std::int64_t>(sec);
  if (nsec >= 1'000'000'000) {
    ++s;
    nsec -= 1'000'000'000;
  }
  return {static_cast<std::int32_t>(s), static_cast<std::uint32_t>(nsec)};
}

Entity::Entity(dds_entity_t e) : e_(e) {}
Entity::~Entity() {
  if (e_ > 0) dds_delete(e_);
}
Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    if (e_ > 0) dds_delete(e_);
    e_ = o.e_;
    o.e_ = 0;
  }
  return *this;
}

SampleGuard::SampleGuard(const Scenario& scenario) : scenario_(scenario), owners_(scenario.robots.size()) {
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) names_[scenario.robots[i].name] = static_cast<std::uint32_t>(i);
  const double step = scenario.robot.max_wheel_speed * scenario.sim.dt;
  reach_ = inflated(scenario.bounds, step + scenario.robot.radius);
  max_speed_ = scenario.robot.max_wheel_speed * (1.0 + 1e-9);
  max_tick_ = static_cast<std::uint64_t>(std::ceil(scenario.sim.max_time / scenario.sim.dt)) + 2;
}

std::optional<std::uint32_t> SampleGuard::robot(const char* name) {
  const auto it = names_.find(name);
  if (it == names_.end()) {
    drop("unknown_robot");
    return std::nullopt;
  }
  return it->second;
}

bool SampleGuard::owner(std::uint32_t i, const dds_guid_t& participant) {
  std::optional<dds_guid_t>& o = owners_[i];
  if (!o) o = participant;
  if (std::memcmp(o->v, participant.v, sizeof participant.v) == 0) return true;
  drop("impostor");
  return false;
}

bool Gate::admit(const char* robot, dds_instance_handle_t writer, std::size_t items) {
  // An empty name is the clock's: the recorder's, not a robot's.
  if (robot != nullptr && !names_.contains(robot)) {
    ++unknown_;
    return false;
  }
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard lock(mutex_);
  // Writers that went away leave their windows; writers are few, but bound the table anyway.
  if (windows_.size() > 4096) windows_.clear();
  Window& w = windows_[writer];
  if (now - w.start > std::chrono::seconds(1)) w = {now, 0, 0};
  w.samples += 1;
  w.items += static_cast<double>(items);
  if (w.samples <= limits_.samples && w.items <= limits_.items) return true;
  ++limited_;
  return false;
}

bool SampleGuard::tick(std::uint64_t t) {
  if (t <= max_tick_) return true;
  drop("bad_tick");
  return false;
}

bool SampleGuard::state(const StateMsg& s) {
  if (!finite({s.pose.position.x, s.pose.position.y, s.pose.yaw, s.v_left, s.v_right, s.clearance})) {
    drop("not_finite");
    return false;
  }
  if (!contains(reach_, s.pose.position) || std::abs(s.pose.yaw) > 4.0 || std::abs(s.v_left) > max_speed_ ||
      std::abs(s.v_right) > max_speed_ || s.clearance > scenario_.sensor.range ||
      s.status > RobotStatus::Lost || s.plan_status > PlanStatus::Unreachable) {
    drop("out_of_bounds");
    return false;
  }
  return tick(s.tick);
}

bool SampleGuard::virtual_obstacle(const VirtualObstacle& v) {
  if (!finite({v.center.x, v.center.y, v.radius})) {
    drop("not_finite");
    return false;
  }
  const Vec2 size = scenario_.bounds.max - scenario_.bounds.min;
  if (!contains(reach_, v.center) || v.radius <= 0.0 || v.radius > std::hypot(size.x, size.y)) {
    drop("out_of_bounds");
    return false;
  }
  return true;
}

bool SampleGuard::map_cell(const MapCell& c) {
  // The finest map grid any planner takes is far coarser than 1e-3 m.
  const Vec2 size = scenario_.bounds.max - scenario_.bounds.min;
  const double cells = std::max(size.x, size.y) / 1e-3 + 2.0;
  // Flags 0 is a cell the lidar's memory cleared again (MemoryMap::integrate_scan): an update
  // like any other. Only bits no MapFlag has are out of bounds.
  constexpr std::uint8_t kAllFlags = kMapRoomy | kMapTight | kMapSolid | kMapClosed | kMapSeen;
  if ((c.flags & ~kAllFlags) != 0 || std::abs(static_cast<double>(c.ix)) > cells ||
      std::abs(static_cast<double>(c.iy)) > cells) {
    drop("out_of_bounds");
    return false;
  }
  return true;
}

Bus::Bus(const Scenario& scenario, std::uint32_t domain, bool reads_clock)
    : scenario_(scenario),
      guard_(scenario),
      state_gate_(guard_.names(), {}),
      vo_gate_(guard_.names(), {}),
      cell_gate_(guard_.names(), {.samples = 2'000, .items = 2'000'000}),
      clock_gate_(guard_.names(), {}) {
  {
    // A killed agent's readers are forgotten when its lease expires; until then reliable writers
    // keep data for it. Two seconds, not Cyclone's ten, so that a SIGKILL costs the others little.
    Qos q;
    dds_qset_liveliness(q.q, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(2));
    participant_ = Entity(check(dds_create_participant(domain, q.q, nullptr), "create participant"));
  }
  const dds_entity_t p = participant_.get();
  state_t_ = Entity(check(dds_create_topic(p, &forage_msgs_msg_dds__RobotState__desc, "rt/forage/robot_state",
                                           nullptr, nullptr), "create topic robot_state"));
  vo_t_ = Entity(check(dds_create_topic(p, &forage_msgs_msg_dds__VirtualObstacles__desc,
                                        "rt/forage/virtual_obstacles", nullptr, nullptr),
                       "create topic virtual_obstacles"));
  cell_t_ = Entity(check(dds_create_topic(p, &forage_msgs_msg_dds__MapCells__desc, "rt/forage/map_cells", nullptr,
                                          nullptr), "create topic map_cells"));
  clock_t_ = Entity(check(dds_create_topic(p, &forage_msgs_msg_dds__Clock__desc, "rt/forage/clock", nullptr, nullptr),
                          "create topic clock"));
  status_t_ = Entity(check(dds_create_topic(p, &forage_msgs_msg_dds__RobotStatus__desc, "rt/forage/robot_status",
                                            nullptr, nullptr), "create topic robot_status"));
  set_gate<StateT>(state_t_.get(), state_gate_);
  set_gate<VosT>(vo_t_.get(), vo_gate_);
  set_gate<CellsT>(cell_t_.get(), cell_gate_);
  set_gate<ClockT>(clock_t_.get(), clock_gate_);
  const auto robots = static_cast<std::int32_t>(std::min<std::size_t>(scenario.robots.size(), 10'000));
  auto endpoints = [&](Entity& topic, Entity& w, Entity* r, auto set_qos, std::int32_t depth, const char* name) {
    Qos wq, rq;
    set_qos(wq, rq, depth);
    w = Entity(check(dds_create_writer(p, topic.get(), wq.q, nullptr), name));
    if (r != nullptr) *r = Entity(check(dds_create_reader(p, topic.get(), rq.q, nullptr), name));
  };
  endpoints(state_t_, state_w_, &state_r_, pose_qos, 8 * robots + 64, "robot_state endpoints");
  endpoints(vo_t_, vo_w_, &vo_r_, shared_qos, 4096, "virtual_obstacles endpoints");
  endpoints(cell_t_, cell_w_, &cell_r_, shared_qos, 4096, "map_cells endpoints");
  endpoints(clock_t_, clock_w_, reads_clock ? &clock_r_ : nullptr, latest_qos, 1, "clock endpoints");
  endpoints(status_t_, status_w_, nullptr, latest_qos, robots + 16, "robot_status endpoints");
  waitset_ = Entity(check(dds_create_waitset(p), "create waitset"));
  for (const Entity* r : {&state_r_, &vo_r_, &cell_r_, &clock_r_}) {
    if (r->get() <= 0) continue;
    const dds_entity_t cond = check(dds_create_readcondition(r->get(), DDS_ANY_STATE), "create readcondition");
    check(dds_waitset_attach(waitset_.get(), cond, r->get()), "attach readcondition");
  }
}

void Bus::write(const StateMsg& s, double dt) {
  StateT m{};
  m.header = header(static_cast<double>(s.tick) * dt);
  copy_name(m.robot, sizeof m.robot, scenario_.robots.at(s.robot).name);
  m.tick = s.tick;
  m.x = s.pose.position.x;
  m.y = s.pose.position.y;
  m.yaw = s.pose.yaw;
  m.v_left = s.v_left;
  m.v_right = s.v_right;
  m.linear = 0.5 * (s.v_left + s.v_right);
  m.angular = (s.v_right - s.v_left) / scenario_.robot.wheel_base;
  m.status = static_cast<std::uint8_t>(s.status);
  m.plan_status = static_cast<std::uint8_t>(s.plan_status);
  m.moved = s.moved;
  m.collided = s.collided;
  m.local_minimum = s.local_minimum;
  m.clearance = s.clearance;
  copy_name(m.mode, sizeof m.mode, s.mode);
  m.virtual_obstacles = s.virtual_obstacles;
  m.map_cells = s.map_cells;
  dds_write(state_w_.get(), &m);
}

/// Writes items in samples of at most `per_sample`: Msg's sequence `seq` of Wire elements.
template <class Msg, class Wire, class Item, class Convert>
void write_chunks(dds_entity_t writer, const std::string& robot, std::uint64_t tick, double dt,
                  std::span<const Item> items, std::size_t per_sample, auto Msg::*seq, Convert convert) {
  std::vector<Wire> buf;
  for (std::size_t begin = 0; begin < items.size(); begin += per_sample) {
    const std::size_t end = std::min(items.size(), begin + per_sample);
    buf.clear();
    for (std::size_t k = begin; k < end; ++k) buf.push_back(convert(items[k]));
    Msg m{};
    m.header = header(static_cast<double>(tick) * dt);
    copy_name(m.robot, sizeof m.robot, robot);
    m.tick = tick;
    auto& sequence = m.*seq;
    sequence._length = sequence._maximum = static_cast<std::uint32_t>(buf.size());
    sequence._buffer = buf.data();
    sequence._release = false;
    dds_write(writer, &m);
  }
}

void Bus::write_virtual_obstacles(std::uint32_t robot, std::uint64_t tick, double dt,
                                  std::span<const VirtualObstacle> v) {
  write_chunks<VosT, forage_msgs_msg_dds__VirtualObstacle_>(
      vo_w_.get(), scenario_.robots.at(robot).name, tick, dt, v, kVosPerSample, &VosT::items,
      [](const VirtualObstacle& o) { return forage_msgs_msg_dds__VirtualObstacle_{o.center.x, o.center.y, o.radius}; });
}

void Bus::write_map_cells(std::uint32_t robot, std::uint64_t tick, double dt, std::span<const MapCell> c) {
  write_chunks<CellsT, forage_msgs_msg_dds__MapCell_>(
      cell_w_.get(), scenario_.robots.at(robot).name, tick, dt, c, kCellsPerSample, &CellsT::cells,
      [](const MapCell& m) { return forage_msgs_msg_dds__MapCell_{m.ix, m.iy, m.flags}; });
}

void Bus::write(const ClockMsg& c, double dt) {
  ClockT m{};
  m.header = header(static_cast<double>(c.tick) * dt);
  m.tick = c.tick;
  m.stop = c.stop;
  const std::size_t n = std::min<std::size_t>(c.lost.size(), 256);
  std::vector<std::array<char, 65>> names(n);
  for (std::size_t k = 0; k < n; ++k) copy_name(names[k].data(), 65, scenario_.robots.at(c.lost[k]).name);
  m.lost._length = m.lost._maximum = static_cast<std::uint32_t>(n);
  m.lost._buffer = reinterpret_cast<char(*)[65]>(names.data());
  m.lost._release = false;
  dds_write(clock_w_.get(), &m);
}

void Bus::write(const StatusMsg& s, double t) {
  StatusT m{};
  m.header = header(t);
  copy_name(m.robot, sizeof m.robot, scenario_.robots.at(s.robot).name);
  copy_name(m.status, sizeof m.status, std::string(to_string(s.status)));
  dds_write(status_w_.get(), &m);
}

bool Bus::from_owner(dds_entity_t reader, const dds_sample_info_t& info, std::uint32_t robot) {
  auto it = participants_.find(info.publication_handle);
  if (it == participants_.end()) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, info.publication_handle);
    if (ep == nullptr) {
      guard_.drop("unknown_writer");
      return false;
    }
    if (participants_.size() > 4096) participants_.clear();
    it = participants_.emplace(info.publication_handle, ep->participant_key).first;
    dds_builtintopic_free_endpoint(ep);
  }
  return guard_.owner(robot, it->second);
}

void Bus::take(std::vector<StateMsg>& out) {
  take_all<StateT>(state_r_.get(), [&](const StateT& m, const dds_sample_info_t& info) {
    const auto robot = guard_.robot(m.robot);
    if (!robot) return;
    StateMsg s{.robot = *robot,
               .tick = m.tick,
               .pose = {{m.x, m.y}, m.yaw},
               .v_left = m.v_left,
               .v_right = m.v_right,
               .status = static_cast<RobotStatus>(m.status),
               .plan_status = static_cast<PlanStatus>(m.plan_status),
               .moved = m.moved,
               .collided = m.collided,
               .local_minimum = m.local_minimum,
               .clearance = m.clearance,
               .mode = m.mode,
               .virtual_obstacles = m.virtual_obstacles,
               .map_cells = m.map_cells};
    // Checked before its sender is: a sample that is not valid binds no name to anyone.
    if (guard_.state(s) && from_owner(state_r_.get(), info, *robot)) out.push_back(std::move(s));
  });
}

void Bus::take(std::vector<ItemsMsg<VirtualObstacle>>& out) {
  take_all<VosT>(vo_r_.get(), [&](const VosT& m, const dds_sample_info_t& info) {
    const auto robot = guard_.robot(m.robot);
    if (!robot || !guard_.tick(m.tick)) return;
    ItemsMsg<VirtualObstacle> msg{*robot, m.tick, {}, 1e-9 * static_cast<double>(dds_time() - info.source_timestamp)};
    const double t = static_cast<double>(m.tick) * scenario_.sim.dt;
    for (std::uint32_t k = 0; k < m.items._length; ++k) {
      const auto& v = m.items._buffer[k];
      const VirtualObstacle vo{{v.x, v.y}, v.radius, *robot, t};
      if (!guard_.virtual_obstacle(vo)) return;  // one bad item discredits its sample
      msg.items.push_back(vo);
    }
    if (from_owner(vo_r_.get(), info, *robot)) out.push_back(std::move(msg));
  });
}

void Bus::take(std::vector<ItemsMsg<MapCell>>& out) {
  take_all<CellsT>(cell_r_.get(), [&](const CellsT& m, const dds_sample_info_t& info) {
    const auto robot = guard_.robot(m.robot);
    if (!robot || !guard_.tick(m.tick)) return;
    ItemsMsg<MapCell> msg{*robot, m.tick, {}, 1e-9 * static_cast<double>(dds_time() - info.source_timestamp)};
    const double t = static_cast<double>(m.tick) * scenario_.sim.dt;
    for (std::uint32_t k = 0; k < m.cells._length; ++k) {
      const auto& c = m.cells._buffer[k];
      const MapCell cell{c.ix, c.iy, c.flags, *robot, t};
      if (!guard_.map_cell(cell)) return;
      msg.items.push_back(cell);
    }
    if (from_owner(cell_r_.get(), info, *robot)) out.push_back(std::move(msg));
  });
}

void Bus::take(std::vector<ClockMsg>& out) {
  if (clock_r_.get() <= 0) return;
  take_all<ClockT>(clock_r_.get(), [&](const ClockT& m, const dds_sample_info_t&) {
    if (!guard_.tick(m.tick)) return;
    ClockMsg c{m.tick, m.stop, {}};
    for (std::uint32_t k = 0; k < m.lost._length; ++k) {
      char name[65];
      std::memcpy(name, m.lost._buffer[k], 65);
      name[64] = '\0';
      if (const auto robot = guard_.robot(name)) c.lost.push_back(*robot);
    }
    out.push_back(std::move(c));
  });
}

std::map<std::string, std::uint64_t> Bus::dropped() const {
  std::map<std::string, std::uint64_t> out = guard_.dropped();
  for (const Gate* g : {&state_gate_, &vo_gate_, &cell_gate_, &clock_gate_}) {
    if (g->unknown() > 0) out["unknown_robot"] += g->unknown();
    if (g->limited() > 0) out["rate_limited"] += g->limited();
  }
  return out;
}

void Bus::wait(double seconds) {
  dds_attach_t xs[8];
  dds_waitset_wait(waitset_.get(), xs, 8, static_cast<dds_duration_t>(seconds * 1e9));
}

}  // namespace forage::dds
