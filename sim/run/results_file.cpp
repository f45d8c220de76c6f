#include "sim/run/results_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/core/input_error.hpp"
#include "sim/engine/state_archive.hpp"
#include "sim/engine/step.hpp"
#include "sim/run/run_files.hpp"

#ifndef PUSHBELT_VERSION
#define PUSHBELT_VERSION "unknown"
#endif

namespace pushbelt {

std::string series_unit(const std::string& c) {
  namespace t = run_files::ts;
  static const std::map<std::string, std::string> units = {
      {t::time, "s"},          {t::Tp, "N m"},          {t::Ts, "N m"},          {t::Fp, "N"},
      {t::Fs, "N"},            {t::omega_p, "rad/s"},   {t::omega_s, "rad/s"},   {t::ratio_geometric, "1"},
      {t::ratio_speed, "1"},   {t::ratio_reference, "1"},   {t::slip, "1"},          {t::traction, "1"},      {t::psi, "1"},
      {t::efficiency, "1"},    {t::band_tension, "N"},  {t::compression_lower, "N"}, {t::compression_upper, "N"},
      {t::drive_torque_p, "N m"}, {t::drive_torque_s, "N m"}, {t::input_work, "J"}, {t::output_work, "J"},
      {t::dissipated, "J"},    {t::stored, "J"},        {t::energy_balance_error, "1"}, {t::Rp_sheave, "m"},
      {t::Rs_sheave, "m"},     {t::clamping_force_s, "N"}, {t::control_slip, "1"}};
  if (const auto it = units.find(c); it != units.end()) return it->second;
  if (c.rfind(t::dissipated_prefix, 0) == 0) return "J";
  return "1";
}

long history_steps(const Model& m, const HistoryOptions& o) {
  if (!(o.interval > 0)) return 0;
  return std::max(1L, std::lround(o.interval / m.opt.dt));
}

// The flat tables of /contacts, one per column of ContactRows.
struct ResultsFile::ContactTables {
  H5Table kind, first, second, point, position, normal, slip_velocity, friction, penetration, penetration_rate, mu, normal_force, creep,
      friction_power, power, dissipated, friction_work;
};

// /wear/fv (one row per block on a pulley per sample) and /wear/passes (one per finished pass).
struct ResultsFile::FvTables {
  H5Table time, block, pulley, pass, angle, normal_force, slip_speed, friction_power;
  H5Table p_block, p_pulley, p_pass, p_entry, p_exit, p_peak_force, p_slip_at_peak, p_peak_slip, p_force_at_peak, p_work;
};

namespace {

constexpr long long chunk_rows_series = 1024, chunk_rows_records = 1, chunk_rows_flat = 8192;

}  // namespace

void ResultsFile::open_tables(bool create, const Model& m) {
  const long long nb = m.block.count, nodes = m.ring.node_count();
  auto table = [&](const std::string& name, const std::vector<long long>& shape, H5Type type, const std::string& unit, long long chunk) {
    return create ? file_.create_table(name, shape, type, unit, chunk) : file_.open_table(name);
  };
  series_names_ = run_files::timeseries_columns();
  series_.clear();
  for (const std::string& c : series_names_) series_.push_back(table("/series/" + c, {}, H5Type::f64, series_unit(c), chunk_rows_series));

  record_time_ = table("/blocks/time", {}, H5Type::f64, "s", 256);
  block_pos_ = table("/blocks/position", {nb, 3}, H5Type::f64, "m", chunk_rows_records);
  block_quat_ = table("/blocks/quaternion", {nb, 4}, H5Type::f64, "1", chunk_rows_records);
  block_vel_ = table("/blocks/velocity", {nb, 3}, H5Type::f64, "m/s", chunk_rows_records);
  block_omega_ = table("/blocks/angular_velocity", {nb, 3}, H5Type::f64, "rad/s", chunk_rows_records);
  // Scalars per body keep a component axis of length 1: ParaView's XDMF reader takes the last axis
  // of a record's slab for the components.
  block_compression_ = table("/blocks/compression", {nb, 1}, H5Type::f64, "N", chunk_rows_records);
  // The block's running and radial axes in the world: what a glyph in ParaView is oriented by.
  block_running_ = table("/blocks/running_direction", {nb, 3}, H5Type::f64, "1", chunk_rows_records);
  block_radial_ = table("/blocks/radial_direction", {nb, 3}, H5Type::f64, "1", chunk_rows_records);
  ring_pos_ = table("/rings/position", {nodes, 3}, H5Type::f64, "m", chunk_rows_records);
  ring_tension_ = table("/rings/tension", {nodes, 1}, H5Type::f64, "N", chunk_rows_records);

  contact_time_ = table("/contacts/time", {}, H5Type::f64, "s", 256);
  contact_offset_ = table("/contacts/first_row", {}, H5Type::i32, "1", 256);
  contact_count_ = table("/contacts/rows", {}, H5Type::i32, "1", 256);
  contact_ = std::make_unique<ContactTables>();
  ContactTables& c = *contact_;
  auto flat = [&](const std::string& name, long long width, H5Type type, const std::string& unit) {
    return table("/contacts/" + name, width > 1 ? std::vector<long long>{width} : std::vector<long long>{}, type, unit, chunk_rows_flat);
  };
  c.kind = flat("kind", 1, H5Type::i32, "1");
  c.first = flat("first", 1, H5Type::i32, "1");
  c.second = flat("second", 1, H5Type::i32, "1");
  c.point = flat("point", 1, H5Type::i32, "1");
  c.position = flat("position", 3, H5Type::f64, "m");
  c.normal = flat("normal", 3, H5Type::f64, "1");
  c.slip_velocity = flat("slip_velocity", 3, H5Type::f64, "m/s");
  c.friction = flat("friction_force", 3, H5Type::f64, "N");
  c.penetration = flat("penetration", 1, H5Type::f64, "m");
  c.penetration_rate = flat("penetration_rate", 1, H5Type::f64, "m/s");
  c.mu = flat("mu", 1, H5Type::f64, "1");
  c.normal_force = flat("normal_force", 1, H5Type::f64, "N");
  c.friction_power = flat("friction_power", 1, H5Type::f64, "W");
  c.power = flat("power", 1, H5Type::f64, "W");
  c.dissipated = flat("dissipated", 1, H5Type::f64, "J");
  c.friction_work = flat("friction_work", 1, H5Type::f64, "J");
  c.creep = flat("creep", 1, H5Type::f64, "m");

  fv_ = std::make_unique<FvTables>();
  FvTables& f = *fv_;
  auto fv = [&](const std::string& name, H5Type type, const std::string& unit) { return table("/wear/" + name, {}, type, unit, chunk_rows_flat); };
  f.time = fv("fv/time", H5Type::f64, "s");
  f.block = fv("fv/block", H5Type::i32, "1");
  f.pulley = fv("fv/pulley", H5Type::i32, "1");
  f.pass = fv("fv/pass", H5Type::i32, "1");
  f.angle = fv("fv/angle", H5Type::f64, "rad");
  f.normal_force = fv("fv/normal_force", H5Type::f64, "N");
  f.slip_speed = fv("fv/slip_speed", H5Type::f64, "m/s");
  f.friction_power = fv("fv/friction_power", H5Type::f64, "W");
  f.p_block = fv("passes/block", H5Type::i32, "1");
  f.p_pulley = fv("passes/pulley", H5Type::i32, "1");
  f.p_pass = fv("passes/pass", H5Type::i32, "1");
  f.p_entry = fv("passes/entry_time", H5Type::f64, "s");
  f.p_exit = fv("passes/exit_time", H5Type::f64, "s");
  f.p_peak_force = fv("passes/peak_normal_force", H5Type::f64, "N");
  f.p_slip_at_peak = fv("passes/slip_at_peak_force", H5Type::f64, "m/s");
  f.p_peak_slip = fv("passes/peak_slip_speed", H5Type::f64, "m/s");
  f.p_force_at_peak = fv("passes/force_at_peak_slip", H5Type::f64, "N");
  f.p_work = fv("passes/friction_work", H5Type::f64, "J");
}

ResultsFile::ResultsFile(const Model& m, const std::string& path, const HistoryOptions& options, const std::string& scenario_yaml)
    : file_(H5File::create(path)),
      options_(options),
      history_steps_(history_steps(m, options)),
      recorder_(m, options.contacts),
      wear_steady_(m),
      wear_tail_(m) {
  file_.set_attribute("/", "scenario", scenario_yaml);
  file_.set_attribute("/", "program", std::string("pushbelt ") + PUSHBELT_VERSION);
  file_.set_attribute("/", "source", m.source);
  file_.set_attribute("/", "units", "SI: every dataset's `unit` attribute names its unit");
  file_.set_attribute("/", "history_interval", history_steps_ > 0 ? double(history_steps_) * m.opt.dt : 0.0);
  file_.set_attribute("/", "dt", m.opt.dt);
  open_tables(true, m);
  file_.set_attribute("/blocks/quaternion", "order", "w, x, y, z: the block frame (belt/block_geometry.hpp) in the world");
  file_.set_attribute("/blocks/compression", "meaning", "face force of each block on the next");
  file_.set_attribute("/rings/tension", "meaning", "tension of the segment from each node to the next of its layer");
  file_.set_attribute("/contacts", "kinds",
                      "0 block_sheave (first block, second sheave face 2 pulley + (0: +z face, 1: -z face), point flank point); "
                      "1 block_block (first block b, second b + 1, point face point); 2 nose; 3 saddle (second ring node, point "
                      "pack * saddle_per_pack + i); 4 head (point pack); 5 pillar (point pack * layers + layer); 6 ring_ring "
                      "(first node of layer k, second node of layer k - 1)");
  file_.set_attribute("/contacts", "normal", "the direction the contact pushes the first body");
  file_.set_attribute("/contacts", "dissipated", "energy the contact point dissipated (friction and normal damping) since its previous row");
  file_.set_attribute("/contacts", "friction_work", "the friction's part of it");
  file_.set_attribute("/contacts", "creep", "the spring-slider's creep since the contact closed, as its stick_creep_length counts it");
  // Which ring node follows which, for the layers' polylines (closed loops): node l n + i to l n + i + 1.
  const int n = m.ring.nodes;
  std::vector<int> lines;
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    for (int i = 0; i < n; ++i) {
      lines.push_back(l * n + i);
      lines.push_back(l * n + (i + 1) % n);
    }
  }
  file_.write_array("/rings/segments", lines, {(long long)lines.size() / 2, 2}, "1");
  std::vector<int> layer_of(std::size_t(m.ring.node_count()));
  for (int i = 0; i < m.ring.node_count(); ++i) layer_of[std::size_t(i)] = i / n;
  file_.write_array("/rings/layer", layer_of, {(long long)layer_of.size()}, "1");
}

// The recorders' state in a checkpoint: options, row counts, wear maps, contact counters.
void io(StateArchive& a, WearMaps& w) {
  io_all(a, w.sheave_power_, w.sheave_work_, w.sheave_normal_, w.flank_power_, w.flank_work_, w.flank_normal_, w.block_samples_,
         w.passes_in_window_, w.last_work_, w.samples_, w.started_, w.window_start_, w.window_end_, w.pass_count_, w.pass_last_work_);
  const std::size_t n = a.count(w.open_.size(), 8);
  if (a.reading()) w.open_.assign(n, BlockPass{});
  for (BlockPass& p : w.open_) {
    io_all(a, p.block, p.pulley, p.pass, p.entry_time, p.exit_time, p.peak_normal_force, p.slip_at_peak_force, p.peak_slip_speed,
           p.force_at_peak_slip, p.friction_work);
  }
}

namespace {
void io(StateArchive& a, ResultsProgress& p) { io_all(a, p.series, p.history, p.contact_rows, p.fv, p.passes); }
void io(StateArchive& a, HistoryOptions& o) { io_all(a, o.interval, o.contacts.blocks, o.contacts.pulley); }
}  // namespace

std::string ResultsFile::save_state() {
  ResultsProgress p = progress();
  file_.flush();
  StateArchive a = StateArchive::writer();
  io(a, options_);
  io(a, p);
  io(a, wear_steady_);
  io(a, wear_tail_);
  for (auto& c : recorder_.counters()) io(a, c);
  for (auto& c : recorder_.friction_counters()) io(a, c);
  io(a, last_record_time_);
  return a.bytes();
}

ResultsFile::ResultsFile(const Model& m, const std::string& path, const std::string& saved)
    : file_(H5File::open(path)), recorder_(m, {}), wear_steady_(m), wear_tail_(m) {
  StateArchive a = StateArchive::reader(saved);
  ResultsProgress p;
  try {
    io(a, options_);
    io(a, p);
    io(a, wear_steady_);
    io(a, wear_tail_);
    recorder_ = ContactRecorder(m, options_.contacts);
    for (auto& c : recorder_.counters()) io(a, c);
    for (auto& c : recorder_.friction_counters()) io(a, c);
    io(a, last_record_time_);
  } catch (const ArchiveError& e) {
    throw InputError(path, 0, "", std::string("the checkpoint's record of this file is damaged: ") + e.what(), "the results.h5 of the checkpoint's run");
  }
  history_steps_ = history_steps(m, options_);
  open_tables(false, m);
  const ResultsProgress have = progress();
  if (have.series < p.series || have.history < p.history || have.contact_rows < p.contact_rows || have.fv < p.fv || have.passes < p.passes) {
    throw InputError(path, 0, "", "holds fewer rows than the checkpoint beside it covers", "the results.h5 the run wrote up to its checkpoint");
  }
  for (H5Table& t : series_) t.truncate(p.series);
  for (H5Table* t : {&record_time_, &block_pos_, &block_quat_, &block_vel_, &block_omega_, &block_compression_, &block_running_, &block_radial_, &ring_pos_,
                     &ring_tension_, &contact_time_, &contact_offset_, &contact_count_}) {
    t->truncate(p.history);
  }
  ContactTables& c = *contact_;
  for (H5Table* t : {&c.kind, &c.first, &c.second, &c.point, &c.position, &c.normal, &c.slip_velocity, &c.friction, &c.penetration,
                     &c.penetration_rate, &c.mu, &c.normal_force, &c.friction_power, &c.power, &c.dissipated, &c.friction_work, &c.creep}) {
    t->truncate(p.contact_rows);
  }
  FvTables& f = *fv_;
  for (H5Table* t : {&f.time, &f.block, &f.pulley, &f.pass, &f.angle, &f.normal_force, &f.slip_speed, &f.friction_power}) t->truncate(p.fv);
  for (H5Table* t : {&f.p_block, &f.p_pulley, &f.p_pass, &f.p_entry, &f.p_exit, &f.p_peak_force, &f.p_slip_at_peak, &f.p_peak_slip,
                     &f.p_force_at_peak, &f.p_work}) {
    t->truncate(p.passes);
  }
}

ResultsFile::~ResultsFile() = default;

// The passes that ended since the last call, into /wear/passes.
void ResultsFile::write_passes(const Model& m, const Data& d) {
  passes_.clear();
  wear_steady_.track_passes(m, d, passes_);
  FvTables& f = *fv_;
  for (const BlockPass& s : passes_) {
    f.p_block.append(&s.block, 1), f.p_pulley.append(&s.pulley, 1), f.p_pass.append(&s.pass, 1);
    f.p_entry.append(&s.entry_time, 1), f.p_exit.append(&s.exit_time, 1), f.p_peak_force.append(&s.peak_normal_force, 1);
    f.p_slip_at_peak.append(&s.slip_at_peak_force, 1), f.p_peak_slip.append(&s.peak_slip_speed, 1);
    f.p_force_at_peak.append(&s.force_at_peak_slip, 1), f.p_work.append(&s.friction_work, 1);
  }
}

void ResultsFile::add_sample(const Model& m, const Data& d, const std::vector<double>& row) {
  for (std::size_t i = 0; i < series_.size() && i < row.size(); ++i) series_[i].append(&row[i], 1);
  write_passes(m, d);
}

void ResultsFile::add_record(const Model& m, const Data& d, bool captured) {
  const int nb = m.block.count;
  std::vector<double> pos, quat, vel, omega, comp, running, radial;
  pos.reserve(std::size_t(nb) * 3);
  const auto records = block_records(m, d);
  for (int b = 0; b < nb; ++b) {
    const Vec3& x = d.blocks.pos[b];
    pos.insert(pos.end(), {x.x(), x.y(), x.z()});
    const Quat q(d.block_rot[b] * m.block.R_gb.transpose());
    quat.insert(quat.end(), {q.w(), q.x(), q.y(), q.z()});
    const Vec3& v = d.blocks.vel[b];
    vel.insert(vel.end(), {v.x(), v.y(), v.z()});
    const Vec3& w = d.block_omega[b];
    omega.insert(omega.end(), {w.x(), w.y(), w.z()});
    comp.push_back(records[b].compression);
    const Vec3 e = d.block_rot[b] * m.block.running_axis, u = d.block_rot[b] * m.block.radial_axis;
    running.insert(running.end(), {e.x(), e.y(), e.z()});
    radial.insert(radial.end(), {u.x(), u.y(), u.z()});
  }
  std::vector<double> rpos, tension;
  for (int i = 0; i < m.ring.node_count(); ++i) {
    const Vec3& x = d.rings.pos[i];
    rpos.insert(rpos.end(), {x.x(), x.y(), x.z()});
    tension.push_back(d.segment_tension[i]);
  }
  // The contacts' kinematics of this state: captured by its step, or from one more force evaluation
  // on a copy (the end state of a run that stopped early); the records themselves are d's.
  if (captured) {
    recorder_.collect(m, d, rows_);
  } else {
    Data probe = d;
    allocate_capture(probe);
    probe.capture.on = true;
    evaluate_forces(m, probe);
    Data view = d;
    view.capture = std::move(probe.capture);
    recorder_.collect(m, view, rows_);
  }
  const double time = d.time;
  const int first = int(contact_->kind.rows());
  const int count = int(rows_.size());
  record_time_.append(&time, 1);
  block_pos_.append(pos), block_quat_.append(quat), block_vel_.append(vel), block_omega_.append(omega), block_compression_.append(comp);
  block_running_.append(running), block_radial_.append(radial);
  ring_pos_.append(rpos), ring_tension_.append(tension);
  contact_time_.append(&time, 1), contact_offset_.append(&first, 1), contact_count_.append(&count, 1);
  ContactTables& c = *contact_;
  c.kind.append(rows_.kind), c.first.append(rows_.first), c.second.append(rows_.second), c.point.append(rows_.point);
  c.position.append(rows_.position), c.normal.append(rows_.normal), c.slip_velocity.append(rows_.slip_velocity);
  c.friction.append(rows_.friction), c.penetration.append(rows_.penetration), c.penetration_rate.append(rows_.penetration_rate);
  c.mu.append(rows_.mu), c.normal_force.append(rows_.normal_force), c.friction_power.append(rows_.friction_power);
  c.power.append(rows_.power), c.dissipated.append(rows_.dissipated), c.friction_work.append(rows_.friction_work);
  c.creep.append(rows_.creep);
  // The F-v samples of the record: every block in a groove, in the pass it is in.
  write_passes(m, d);
  fv_samples_.clear();
  wear_steady_.fv_samples(m, d, fv_samples_);
  FvTables& f = *fv_;
  std::vector<double> ft, fa, fn, fvs, fp;
  std::vector<int> fb, fpu, fpa;
  for (const FvSample& x : fv_samples_) {
    ft.push_back(x.time), fa.push_back(x.angle), fn.push_back(x.normal_force), fvs.push_back(x.slip_speed), fp.push_back(x.friction_power);
    fb.push_back(x.block), fpu.push_back(x.pulley), fpa.push_back(x.pass);
  }
  f.time.append(ft), f.angle.append(fa), f.normal_force.append(fn), f.slip_speed.append(fvs), f.friction_power.append(fp);
  f.block.append(fb), f.pulley.append(fpu), f.pass.append(fpa);
  last_record_time_ = time;
}

ResultsProgress ResultsFile::progress() const {
  ResultsProgress p;
  p.series = series_.empty() ? 0 : series_[0].rows();
  p.history = record_time_.rows();
  p.contact_rows = contact_->kind.rows();
  p.fv = fv_->time.rows();
  p.passes = fv_->p_block.rows();
  return p;
}

void ResultsFile::finish(const Model& m, const Data& d, bool steady) {
  if (last_record_time_ != d.time) add_record(m, d, false);
  const WearMaps& w = steady ? wear_steady_ : wear_tail_;
  const long long nr = WearMaps::radial_bins, na = WearMaps::angle_bins, np = (long long)m.block.flank_points.size();
  file_.write_array("/wear/sheave/radius_edges", w.radial_edges(), {nr + 1}, "m");
  file_.write_array("/wear/sheave/angle_edges", w.angle_edges(), {na + 1}, "rad");
  std::vector<double> power, work, pressure;
  for (int f = 0; f < 4; ++f) {
    for (double x : w.sheave_power_density(f)) power.push_back(x);
    for (double x : w.sheave_work_density(f)) work.push_back(x);
    for (double x : w.sheave_pressure(f)) pressure.push_back(x);
  }
  file_.write_array("/wear/sheave/friction_power_density", power, {4, nr, na}, "W/m^2");
  file_.write_array("/wear/sheave/friction_work_density", work, {4, nr, na}, "J/m^2");
  file_.write_array("/wear/sheave/pressure", pressure, {4, nr, na}, "Pa");
  file_.set_attribute("/wear/sheave", "faces", "index 2 pulley + (0: the +z face, 1: the -z face); pulley 0 primary, 1 secondary");
  file_.set_attribute("/wear/sheave", "angle", "about the pulley axis from the world x axis, fixed in space");
  file_.write_array("/wear/flank/height", w.flank_heights(m), {2, np}, "m");
  std::vector<int> side(m.block.flank_side.begin(), m.block.flank_side.end());
  file_.write_array("/wear/flank/side", side, {np}, "1");
  file_.write_array("/wear/flank/friction_power_density", w.flank_power_density(), {2, np}, "W/m^2");
  file_.write_array("/wear/flank/friction_work_per_pass", w.flank_work_per_pass(), {2, np}, "J");
  file_.write_array("/wear/flank/normal_force", w.flank_normal_force(), {2, np}, "N");
  file_.set_attribute("/wear/flank", "point_area", w.flank_point_area());
  for (const char* g : {"/wear/sheave", "/wear/flank"}) {
    file_.set_attribute(g, "window_start", w.window_start());
    file_.set_attribute(g, "window_end", w.window_end());
    file_.set_attribute(g, "samples", double(w.samples()));
  }
  file_.close();
}

}  // namespace pushbelt
