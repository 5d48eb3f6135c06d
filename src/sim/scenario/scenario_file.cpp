// Loading and printing a scenario (docs/config.md). One row of kSections per top-level key:
// its reader reads the section's struct through io's strict YAML read archive (types, forms,
// unknown keys, the struct's own Validate()) and then checks what needs the model or the
// other sections; its printer writes the same struct with the write archive, so that
// --print-config reads back to the same Scenario.
#include <Eigen/LU>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "scole/core/format.hpp"
#include "scole/core/shortest_text.hpp"
#include "scole/io/config_node.hpp"
#include "scole/io/model_file.hpp"
#include "scole/io/yaml_archive.hpp"
#include "scole/sim/scenario.hpp"
#include "../jobs/size_limits.hpp"

namespace scole::sim {

using io::ConfigNode;
using io::FailAt;
using io::YamlReadArchive;
using io::YamlWriteArchive;

const char* ToString(SimulationConfig::Equations e) { return NameOf(e); }
const char* ToString(EnvironmentType t) { return NameOf(t); }

void EnvironmentConfig::Validate() const {
  if (eccentricity >= 1)
    throw InputError({}, "eccentricity", "not a closed orbit", std::to_string(eccentricity), "0 <= e < 1");
}

void ModesConfig::Validate() const {
  if (count < 1 || count > 500)
    throw InputError({}, "count", "out of range", std::to_string(count), "an integer from 1 to 500");
}

int SimulationConfig::ResolvedMaxOrder(Equations equations, EnvironmentType environment, integrate::Method method) {
  // Measured on the bundled configs (docs/performance.md, "Solver defaults"). BDF above order 2
  // is not stable on the imaginary axis, where the undamped, stiff modes sit that nothing
  // damps: every FE mode of the free-space first-order equations at full order (order 2: the
  // 180-degree roll in 48 s instead of more than 400 s), the cable's static shapes of the
  // tabulated laboratory equations (3 times faster, the same answer to 2e-5). Not in orbit
  // (clamped modes only: order 2 loses accuracy at the same tolerances), nor for the
  // quasi-modal and nonlinear equations, nor for Adams (limited by its fixed-point iteration).
  const bool stiff_undamped = environment == EnvironmentType::kSpace || environment == EnvironmentType::kLaboratory;
  if (method == integrate::Method::kBdf && equations == Equations::kFirstOrder && stiff_undamped) return 2;
  return 0;
}

std::string SimulationConfig::ExportTag(double t) { return "matrices-t" + Fmt("%.4f", t) + "-"; }

void SimulationConfig::Validate() const {
  auto range = [](const char* key, int v, int lo, int hi, const char* allowed) {
    if (v < lo || v > hi) throw InputError({}, key, "out of range", std::to_string(v), allowed);
  };
  range("modes", modes, 0, 2000, "0 to 2000");
  range("cable_modes", cable_modes, 0, 500, "0 (every FE DOF) to 500");
  if (damping_ratio >= 1)
    throw InputError({}, "damping_ratio", "out of range", std::to_string(damping_ratio), "0 <= ratio < 1");
  if (export_times.size() > 100)
    throw InputError({}, "export_matrices_at", "too many export times", std::to_string(export_times.size()),
                     "at most 100");
  for (std::size_t i = 0; i < export_times.size(); ++i)  // each set's files need their own names
    for (std::size_t j = 0; j < i; ++j)
      if (ExportTag(export_times[i]) == ExportTag(export_times[j]))
        throw InputError({}, "export_matrices_at", "two export times give the same file names (" +
                         ExportTag(export_times[i]) + "*.mtx)", Fmt("%.17g", export_times[j]) + " and " +
                         Fmt("%.17g", export_times[i]), "times that differ when printed to 0.0001 s");
  if (eigen_times.size() > 200)
    throw InputError({}, "eigenvalues_at", "too many times", std::to_string(eigen_times.size()), "at most 200");
  range("eigen_count", eigen_count, 1, 500, "1 to 500");
}

bool SensorConfig::Measures(const std::string& what) const {
  return std::find(measure.begin(), measure.end(), what) != measure.end();
}

bool SensorConfig::In(const std::string& frame_name) const {
  return std::find(frame.begin(), frame.end(), frame_name) != frame.end();
}

namespace {

// Each word of `words` one of `allowed`, used once, at least one.
template <std::size_t N>
void CheckWords(const char* key, const std::vector<std::string>& words, const char* const (&allowed)[N]) {
  std::string all;
  for (const char* a : allowed) all += (all.empty() ? "" : ", ") + std::string(a);
  if (words.empty()) throw InputError({}, key, "an empty list", "[]", "a list of " + all);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (std::find(std::begin(allowed), std::end(allowed), words[i]) == std::end(allowed))
      throw InputError({}, key, "not an allowed value", words[i], all);
    if (std::find(words.begin(), words.begin() + i, words[i]) != words.begin() + i)
      throw InputError({}, key, "listed twice", words[i], "each of " + all + " once");
  }
}

}  // namespace

void SensorConfig::Validate() const {
  if (point.has_value() == member.has_value())
    throw InputError({}, "", "a sensor sits at a point or at a station of a member", "",
                     "point: NAME, or member: NAME with at: FRACTION");
  if (member && !at) throw InputError({}, "at", "a station along a member needs its fraction", "", "at: 0 to 1");
  if (at && !(*at >= 0 && *at <= 1))
    throw InputError({}, "at", "outside the member", Fmt("%.6g", *at), "a fraction of its length, 0 to 1");
  CheckWords("measure", measure, kMeasures);
  CheckWords("frame", frame, kFrames);
}

namespace {

bool InLaboratory(const Scenario& s) { return s.environment.type == EnvironmentType::kLaboratory; }

/// The `simulation` section's keys, which depend on the environment (cable_modes, ...).
struct SimulationKeys {
  SimulationConfig& config;
  EnvironmentType environment;
  template <typename Archive>
  void Serialize(Archive& a) {
    config.Serialize(a, environment);
  }
  void Validate() const { config.Validate(); }
};

/// The `modes` section's keys, which depend on the environment (the laboratory's terms).
struct ModesKeys {
  ModesConfig& config;
  bool laboratory;
  template <typename Archive>
  void Serialize(Archive& a) {
    config.Serialize(a, laboratory);
  }
  void Validate() const { config.Validate(); }
};

/// The `output` section's keys, which depend on what the run can draw; the sensors and lines
/// of sight of a simulation run.
struct OutputKeys {
  PicturesConfig& config;
  PicturesConfig::Use use;
  std::vector<SensorConfig>& sensors;
  std::vector<PointingConfig>& pointing;
  std::vector<model::LoadStationConfig>& loads;
  template <typename Archive>
  void Serialize(Archive& a) {
    config.Serialize(a, use);
    const Misplaced modal{true, "sensors, lines of sight and member loads are sampled along a simulation run",
                          "remove the key, or add a simulation section"};
    a.Visit(Key("sensors", &sensors, {.form = Form::kFlowMap, .omit_zero = true}), use.plots, modal);
    a.Visit(Key("pointing", &pointing, {.form = Form::kFlowMap, .omit_zero = true}), use.plots, modal);
    a.Visit(Key("loads", &loads, {.form = Form::kFlowMap, .omit_zero = true}), use.plots, modal);
  }
  void Validate() const { config.Validate(); }
};

/// What the scenario's run can draw (PicturesConfig::Use).
PicturesConfig::Use PicturesUse(const Scenario& s) {
  const bool linear = s.simulation && s.simulation->equations != SimulationConfig::Equations::kNonlinear;
  return {.plots = s.simulation.has_value(),
          .motion = linear && s.environment.type == EnvironmentType::kSpace,
          .mode_shapes = !s.simulation.has_value()};
}

// --- actuation: the schemes as written (points by name), and as used (points by coordinates)

/// One discrete actuator as written: {name, force: DIRECTION, point: NAME} or {name, moment: AXIS}.
struct ActuatorKeys {
  std::optional<std::string> name;  ///< default: SCHEME_j
  std::optional<Vec3> force, moment;
  std::optional<std::string> point;  ///< a name under the model's `points`
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("name", &name));
    a.Visit(Key("force", &force, {.form = Form::kAxis}));
    a.Visit(Key("moment", &moment, {.form = Form::kAxis}));
    a.Visit(Key("point", &point, {.required = force.has_value() && !moment.has_value()}));
  }
  void Validate() const {
    if (force.has_value() == moment.has_value())
      throw InputError({}, "", "an actuator has either 'force' or 'moment'", "",
                       "force: DIRECTION at a point, or moment: AXIS");
    if (moment && point)
      throw InputError({}, "point", "a moment acts on the reference body as a whole", "", "remove 'point'");
  }
};

/// One actuation scheme as written.
struct SchemeKeys {
  std::string name;
  maneuver::SchemeSpec::Type type = maneuver::SchemeSpec::Type::kShuttle;
  bool body_actuators = false;  ///< three forces at O and three moments on the body first
  std::vector<ActuatorKeys> actuators;
  /// The distributed law the discrete commands fit (actuation.hpp).
  maneuver::SchemeSpec::Type fits = maneuver::SchemeSpec::Type::kDistributed;
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("name", &name, {.required = true}));
    a.Visit(Key("type", &type, {.required = true}));
    const bool discrete = type == maneuver::SchemeSpec::Type::kDiscrete;
    const Misplaced not_discrete{!discrete, "only for type: discrete", "remove the key"};
    a.Visit(SCOLE_NVP(body_actuators), discrete, not_discrete);
    if constexpr (Archive::reading()) {  // its former name (the paper's reference body is the shuttle), still read
      bool shuttle_actuators = false;
      a.Visit(SCOLE_NVP(shuttle_actuators), discrete, not_discrete);
      if (discrete && a.node().Has("shuttle_actuators") && a.node().Has("body_actuators"))
        a.node()["shuttle_actuators"].Fail("the former name of body_actuators, which is given too",
                                           a.node()["shuttle_actuators"].Scalar(), "body_actuators only");
      body_actuators = body_actuators || shuttle_actuators;
    }
    a.Visit(Key("actuators", &actuators, {.form = Form::kFlowMap, .omit_zero = true}), discrete, not_discrete);
    a.Visit(SCOLE_NVP(fits), discrete, not_discrete);
  }
};

/// The `actuation` section as written.
struct ActuationKeys {
  std::vector<SchemeKeys> schemes;
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(Key("schemes", &schemes, {.required = true}));
  }
  void Validate() const {
    if (schemes.empty() || schemes.size() > 20)
      throw InputError({}, "schemes", "1 to 20 schemes", std::to_string(schemes.size()));
  }
};

/// body_actuators: three forces at O along the body axes, then three moments about them (named
/// shuttle_f*, shuttle_m* in the results, as before the key was renamed).
std::vector<maneuver::Actuator> ShuttleActuators() {
  using A = maneuver::Actuator;
  std::vector<A> six;
  for (int k = 0; k < 6; ++k)
    six.push_back({std::string(k < 3 ? "shuttle_f" : "shuttle_m") + "xyz"[k % 3],
                   k < 3 ? A::Kind::kForce : A::Kind::kMoment, Vec3::Zero(), Vec3::Unit(k % 3)});
  return six;
}

maneuver::Actuator ToActuator(const ConfigNode& u, const ActuatorKeys& k, const std::string& default_name,
                              const model::ModelSpec& model) {
  using A = maneuver::Actuator;
  A act;
  act.kind = k.force ? A::Kind::kForce : A::Kind::kMoment;
  act.direction = k.force ? *k.force : *k.moment;
  if (k.force) {
    const model::PointSpec* ps = model.FindPoint(*k.point);
    if (!ps) u["point"].Fail("unknown point", *k.point, "a name under the model's 'points'");
    act.point = ps->x;
  }
  act.name = k.name.value_or(default_name);
  return act;
}

// The commands must be able to produce any force and moment the maneuver needs (the
// resultant of a force d at p is [d; p x d], of a moment [0; d]).
void CheckResultants(const ConfigNode& e, const maneuver::SchemeSpec& sc) {
  Eigen::MatrixXd C(6, sc.actuators.size());
  for (std::size_t j = 0; j < sc.actuators.size(); ++j) {
    const auto& act = sc.actuators[j];
    if (act.kind == maneuver::Actuator::Kind::kForce)
      C.col(j) << act.direction, act.point.cross(act.direction);
    else
      C.col(j) << Vec3::Zero(), act.direction;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
  if (lu.rank() < 6)
    FailAt(e, "actuators", "the actuators cannot produce every force and moment the maneuver needs",
           "rank " + std::to_string(lu.rank()) + " of 6",
           "forces and moments whose resultants span all six directions (e.g. body_actuators: true)");
}

/// A scheme as used, checked against the model, the environment and the schemes before it.
maneuver::SchemeSpec ToScheme(const ConfigNode& e, const SchemeKeys& k, const Scenario& s) {
  for (const auto& prev : s.actuation.schemes)
    if (prev.name == k.name) e["name"].Fail("duplicate scheme name", k.name, "a name used once");
  maneuver::SchemeSpec sc{k.name, k.type, {}, k.fits};
  if (k.type == maneuver::SchemeSpec::Type::kDiscrete) {
    if (!maneuver::IsDistributed(k.fits))
      e["fits"].Fail("a discrete scheme fits one of the distributed laws", NameOf(k.fits),
                     "distributed (Eq. 60), distributed_rigid, distributed_tangential");
    if (k.body_actuators) sc.actuators = ShuttleActuators();
    for (std::size_t j = 0; j < k.actuators.size(); ++j)
      sc.actuators.push_back(
          ToActuator(e["actuators"].At(j), k.actuators[j], sc.name + "_" + std::to_string(j), s.model));
    if (sc.actuators.empty())
      e.Fail("a discrete scheme needs actuators", "", "body_actuators: true and/or actuators: [...]");
    CheckResultants(e, sc);
  }
  if (sc.type != maneuver::SchemeSpec::Type::kShuttle && s.environment.type != EnvironmentType::kSpace)
    e["type"].Fail(std::string("forces on the appendage are built for free space (in ") +
                       ToString(s.environment.type) + " the maneuver's moment acts on the body)",
                   NameOf(sc.type), "reference_body, or environment.type: space");
  return sc;
}

/// A scheme as written: the six body actuators as the flag, points by name.
SchemeKeys ToKeys(const maneuver::SchemeSpec& sc, const model::ModelSpec& model) {
  SchemeKeys k{sc.name, sc.type, false, {}, sc.fits};
  if (sc.type != maneuver::SchemeSpec::Type::kDiscrete) return k;
  const std::vector<maneuver::Actuator> six = ShuttleActuators();
  std::size_t first = 0;
  if (sc.actuators.size() >= 6) {
    bool same = true;
    for (int j = 0; j < 6; ++j) {
      const maneuver::Actuator &a = sc.actuators[j], &b = six[j];
      same = same && a.name == b.name && a.kind == b.kind && a.direction == b.direction && a.point == b.point;
    }
    if (same) first = 6;
  }
  k.body_actuators = first == 6;
  for (std::size_t j = first; j < sc.actuators.size(); ++j) {
    const maneuver::Actuator& a = sc.actuators[j];
    ActuatorKeys u;
    u.name = a.name;
    if (a.kind == maneuver::Actuator::Kind::kMoment) {
      u.moment = a.direction;
    } else {
      u.force = a.direction;
      u.point = "";
      for (const auto& p : model.points)
        if (p.x == a.point) u.point = p.name;
    }
    k.actuators.push_back(u);
  }
  return k;
}

// --- reference values (data/reference/*.yaml) ----------------------------------------------

std::vector<double> Doubles(const ConfigNode& r) {
  r.ExpectSequence();
  std::vector<double> v;
  for (std::size_t i = 0; i < r.size(); ++i) v.push_back(r.At(i).AsDouble());
  return v;
}

Mat3 Matrix3(const ConfigNode& I) {
  I.ExpectSequence();
  if (I.size() != 3) I.Fail("expected three rows", std::to_string(I.size()) + " rows", "a 3x3 matrix");
  Mat3 m;
  for (int i = 0; i < 3; ++i) m.row(i) = I.At(i).AsVec3().transpose();
  return m;
}

PaperReference LoadReference(const std::string& path, const model::ModelSpec& model, const ConfigNode& from) {
  const ConfigNode r = ConfigNode::Load(path);
  r.ExpectMap({"source", "units", "total_mass", "center_of_mass", "sagged_center_of_mass", "inertia_about_joint",
               "frequencies_hz"});
  const std::string units = r["units"].AsString();
  if (units != model.units.name)
    from.Fail("the reference values are in other units than the model", units, model.units.name);
  PaperReference p;
  p.source = r["source"].AsString();
  if (r.Has("total_mass")) p.total_mass = r["total_mass"].Positive();
  if (r.Has("center_of_mass")) p.center_of_mass = r["center_of_mass"].AsVec3();
  if (r.Has("sagged_center_of_mass")) p.sagged_center_of_mass = r["sagged_center_of_mass"].AsVec3();
  if (r.Has("inertia_about_joint")) p.inertia_about_joint = Matrix3(r["inertia_about_joint"]);
  if (r.Has("frequencies_hz")) {
    const ConfigNode f = r["frequencies_hz"];
    f.ExpectMap({"laboratory", "space"});
    if (f.Has("laboratory")) p.frequencies_laboratory = Doubles(f["laboratory"]);
    if (f.Has("space")) p.frequencies_space = Doubles(f["space"]);
  }
  return p;
}

// --- the sections: read --------------------------------------------------------------------

void ReadModel(const ConfigNode& mr, Scenario& s, BuildCache* cache) {
  s.model_file = io::ResolvePath(s.file, mr.AsString());
  try {
    // With a cache: parsed once per model file text (a sweep's cases name the same file),
    // the file read once, for the key and the parse.
    const std::string text = io::ReadModelText(s.model_file);
    if (!s.model_overrides.empty()) s.resolved_model = io::ResolvedModelText(s.model_file, text, s.model_overrides);
    auto load = [&] { return io::LoadModel(s.model_file, text, s.model_overrides); };
    if (cache) {
      // Keyed on what is read: the file's text, or the resolved model's.
      s.model_key = s.model_file + '\n' + (s.model_overrides.empty() ? text : s.resolved_model);
      s.model = *cache->Get<model::ModelSpec>(s.model_key, [&] { return std::make_shared<const model::ModelSpec>(load()); });
    } else {
      s.model = load();
    }
  } catch (const InputError& e) {
    // A missing model file is the scenario's mistake: say where it was named.
    if (e.where().line == 0 && e.key().empty())
      mr.Fail(std::string("cannot load the model: ") + e.what(), mr.AsString(), "a path relative to the scenario file");
    throw;
  }
}

void ReadEnvironment(const ConfigNode& env, Scenario& s, BuildCache*) {
  EnvironmentConfig& e = s.environment;
  YamlReadArchive::Read(env, e);
  if (InLaboratory(s) && !s.model.suspension)
    env["type"].Fail("the laboratory environment needs a model with a 'suspension' section", NameOf(e.type),
                     "space, or a model with a suspension");
  e.gravity = !InLaboratory(s) ? 0 : std::isnan(e.gravity) ? s.model.units.standard_gravity : e.gravity;
}

void ReadModes(const ConfigNode& m, Scenario& s, BuildCache*) {
  ModesKeys keys{s.modes, InLaboratory(s)};
  YamlReadArchive::Read(m, keys);
}

void ReadReference(const ConfigNode& r, Scenario& s, BuildCache*) {
  s.reference_file = io::ResolvePath(s.file, r.AsString());
  try {
    s.reference = LoadReference(s.reference_file, s.model, r);
  } catch (const InputError& e) {
    if (e.where().line == 0 && e.key().empty())
      r.Fail(std::string("cannot load the reference values: ") + e.what(), r.AsString(),
             "a path relative to the scenario file");
    throw;
  }
}

/// What the simulation section cannot say alone: the equations the environment allows.
void CheckSimulation(const ConfigNode& r, const SimulationConfig& c, EnvironmentType env) {
  using E = SimulationConfig::Equations;
  const std::string where = ToString(env);
  if (r.Has("eigenvalues_at") && c.equations == E::kNonlinear && env == EnvironmentType::kSpace)
    r["eigenvalues_at"].Fail("eigenvalues are those of the first-order equations", "",
                             "equations: first_order or quasi_modal (in orbit and the laboratory: linearised "
                             "from the nonlinear ones)");
  if (env != EnvironmentType::kSpace && c.equations == E::kQuasiModal)
    FailAt(r, "equations",
           "the quasi-modal form runs in free space (in " + where +
               ", first_order integrates the linearised equations in the reduced coordinates of "
               "simulation.modes and cable_modes)",
           ToString(c.equations), "equations: nonlinear or first_order, or environment.type: space");
}

void ReadSimulation(const ConfigNode& r, Scenario& s, BuildCache*) {
  SimulationConfig c;
  SimulationKeys keys{c, s.environment.type};
  YamlReadArchive::Read(r, keys);
  CheckSimulation(r, c, s.environment.type);
  if (c.duration > 0)  // the default end (the maneuver's + 2 s) is checked by the plan
    if (const auto problem = jobs::OutputRowsProblem(c.duration, c.output_step))
      r[r.Has("output_step") ? "output_step" : "duration"].Fail(problem->message, ShortestText(c.output_step),
                                                                problem->allowed);
  s.simulation = c;
}

/// A motion that keeps a rate has no end to run past; the prescribed drive's environment and
/// what it leaves no room for.
void CheckDrive(const ConfigNode& r, const Scenario& s) {
  const ManeuverConfig& m = s.maneuver;
  if (m.type == ManeuverConfig::Type::kNone) return;
  if (!m.ends_at_rest() && s.simulation && s.simulation->duration == 0)
    FailAt(r, "type",
           "this motion keeps its rate after " +
               std::string(m.type == ManeuverConfig::Type::kTable ? "the last row" : "the ramp") +
               ": the run needs simulation.duration",
           NameOf(m.type), "simulation.duration > 0");
  if (m.ResolvedDrive() != maneuver::Drive::kPrescribed) return;
  if (InLaboratory(s))
    FailAt(r, r.Has("drive") ? "drive" : "type",
           "in the laboratory the article hangs from its cable: the joint B moves with the cable, so a rotation about "
           "it cannot be prescribed without holding the joint (the cable's reaction is what turns it)",
           "prescribed", "drive: moment (spin_up and constant_rate are prescribed by default)");
  if (s.simulation && s.simulation->initial_angular_velocity != Vec3::Zero())
    FailAt(r, r.Has("drive") ? "drive" : "type",
           "a prescribed drive gives the body's rotation: simulation.initial.angular_velocity would have no effect",
           "prescribed", "drive: moment, or remove simulation.initial.angular_velocity");
}

/// What the maneuver section cannot say alone: the point, the environment, the equations.
void CheckManeuver(const ConfigNode& r, const Scenario& s) {
  const ManeuverConfig& m = s.maneuver;
  if (m.type != ManeuverConfig::Type::kNone) {
    const auto& susp = s.model.suspension;
    if (InLaboratory(s) && (!susp || m.about != susp->joint.point))
      FailAt(r, "about", "in the laboratory the maneuver turns the article about the joint", m.about,
             susp ? susp->joint.point : "the joint");
    if (m.about != "center_of_mass" && !s.model.FindPoint(m.about))
      r["about"].Fail("unknown point", m.about, "center_of_mass or a name under the model's 'points'");
  }
  if (m.translation && s.environment.type != EnvironmentType::kSpace)
    r["motion"].Fail("translations are built for free space (the hanging article only turns about its joint)",
                     "translation", "rotation, or environment.type: space");
  if (m.translation && s.simulation && s.simulation->equations == SimulationConfig::Equations::kNonlinear)
    r["motion"].Fail("translations run with the first-order equations", "translation",
                     "simulation.equations: first_order or quasi_modal");
  if (!s.simulation) r.Fail("a maneuver needs a 'simulation' section");
  CheckDrive(r, s);
}

/// The trap of a table that stops before the run does, `after` not said: the body is brought
/// to rest at the last row (the default) where the writer may have meant it to go on.
void WarnTableEnd(const ConfigNode& r, Scenario& s) {
  const ManeuverConfig& m = s.maneuver;
  if (m.type != ManeuverConfig::Type::kTable || r.Has("after") || !s.simulation || m.table_time.empty()) return;
  const double last = m.table_time.back(), end = s.simulation->duration;
  if (!(end > last)) return;  // the default duration runs 2 s past a table that rests: as documented
  const SourceLocation at = r["table"].where();
  char text[320];
  std::snprintf(text, sizeof text,
                "maneuver.table: its last row is at %g s, before simulation.duration = %g s: after it the body is braked "
                "to rest and held (after: rest, the default); write 'after: rest' or 'after: continue' to say so",
                last, end);
  s.warnings.push_back(at.file + (at.line > 0 ? ":" + std::to_string(at.line) : std::string()) + ": " + text);
}

void ReadManeuver(const ConfigNode& r, Scenario& s, BuildCache*) {
  if (r.IsMap() && r.Has("type") && r["type"].IsScalar() && r["type"].Scalar() == "none")
    for (const auto& [key, node] : r.Items())  // no motion: every other key would have no effect
      if (key != "type")
        node.Fail("with type: none there is no maneuver: the key has no effect",
                  node.IsScalar() ? node.Scalar() : node.FlowText(), "remove the key, or a maneuver type");
  YamlReadArchive::Read(r, s.maneuver);
  CheckManeuver(r, s);
  WarnTableEnd(r, s);
}

void ReadActuation(const ConfigNode& r, Scenario& s, BuildCache*) {
  ActuationKeys keys;
  YamlReadArchive::Read(r, keys);
  const ConfigNode list = r["schemes"];
  for (std::size_t i = 0; i < keys.schemes.size(); ++i)
    s.actuation.schemes.push_back(ToScheme(list.At(i), keys.schemes[i], s));
  if (s.maneuver.type == ManeuverConfig::Type::kNone) r.Fail("actuation schemes need a maneuver");
}

/// The instants drawn must lie in the run: checked here, with their line, when the run's end
/// is written (simulation.duration); the default end (the maneuver's + 2 s) is checked by the
/// plan, before the run (jobs/plan.cpp, CheckPictures).
void CheckInstantsInRun(const ConfigNode& r, const Scenario& s) {
  if (!s.simulation || !(s.simulation->duration > 0) || !s.pictures) return;
  const double end = s.simulation->duration;
  for (const auto& [section, times] : {std::pair{"timelapse", &s.pictures->timelapse.times},
                                       std::pair{"frames", &s.pictures->frames.times}})
    for (std::size_t k = 0; k < times->size(); ++k)
      if ((*times)[k] > end)
        r[section]["times"].At(k).Fail("an instant after the end of the run", ShortestText((*times)[k]),
                                       "times from 0 to simulation.duration = " + ShortestText(end) + " s");
}

// A point a sensor or a line of sight sits at: on the structure (a member's end or a lumped
// mass there: a mesh node) or attached to the reference body (moving rigidly with it).
void CheckProbePoint(const ConfigNode& n, const std::string& name, const model::ModelSpec& m) {
  if (!m.FindPoint(name)) n.Fail("unknown point", name, "a name under the model's 'points'");
  const auto suspension = [&m](const std::string& member) {
    if (!m.suspension) return false;
    for (const std::string& s : m.suspension->members)
      if (s == member) return true;
    return false;
  };
  for (const model::MemberSpec& mem : m.members)
    if (!suspension(mem.name) && (mem.from == name || mem.to == name)) return;
  for (const model::LumpedMassSpec& l : m.lumped_masses)
    if ((l.body.empty() || l.body == m.reference_body) && l.point == name) return;
  if (m.suspension && m.suspension->joint.point == name) return;  // the joint B, on the reference body
  if (const model::RigidBodySpec* b = m.FindBody(m.reference_body))
    for (const std::string& a : b->attached)
      if (a == name) return;
  n.Fail("the point is neither on the structure nor attached to the reference body", name,
         "an end of a member (not the suspension's), a lumped mass's point, the joint, or a point the reference "
         "body's 'attached' lists");
}

// Sensors and lines of sight against the model: points, members, names used once.
// A member a sensor or a load station sits on: of the structure, not the suspension's.
void CheckProbeMember(const ConfigNode& n, const std::string& member, const model::ModelSpec& m, const char* what) {
  if (m.suspension)
    for (const std::string& sm : m.suspension->members)
      if (sm == member) n.Fail(std::string("the suspension's members carry no ") + what, member, "a member of the structure");
  for (const model::MemberSpec& mem : m.members)
    if (mem.name == member) return;
  n.Fail("unknown member", member, "a name under the model's 'members'");
}

void CheckProbes(const ConfigNode& r, const Scenario& s) {
  std::vector<std::string> names;  // sensors, lines of sight and load stations label columns: each once
  auto unique = [&names](const ConfigNode& n, const std::string& name) {
    for (const std::string& prev : names)
      if (prev == name) n["name"].Fail("duplicate sensor, pointing or load station name", name, "a name used once");
    names.push_back(name);
  };
  for (std::size_t i = 0; i < s.sensors.size(); ++i) {
    const ConfigNode n = r["sensors"].At(i);
    const SensorConfig& c = s.sensors[i];
    unique(n, c.name);
    if (c.point) CheckProbePoint(n["point"], *c.point, s.model);
    if (c.member) CheckProbeMember(n["member"], *c.member, s.model, "sensor");
  }
  for (std::size_t i = 0; i < s.pointing.size(); ++i) {
    const ConfigNode n = r["pointing"].At(i);
    if (s.pointing[i].name == "attitude")  // its columns would be the attitude's own
      n["name"].Fail("the attitude's columns have this name", "attitude", "another name");
    unique(n, s.pointing[i].name);
    CheckProbePoint(n["point"], s.pointing[i].point, s.model);
  }
  for (std::size_t i = 0; i < s.loads.size(); ++i) {
    const ConfigNode n = r["loads"].At(i);
    unique(n, s.loads[i].name);
    CheckProbeMember(n["member"], s.loads[i].member, s.model, "load station");
  }
}

void ReadOutput(const ConfigNode& r, Scenario& s, BuildCache*) {
  PicturesConfig p;
  OutputKeys keys{p, PicturesUse(s), s.sensors, s.pointing, s.loads};
  YamlReadArchive::Read(r, keys);
  s.pictures = p;
  CheckInstantsInRun(r, s);
  CheckProbes(r, s);
}

// --- the sections: print -------------------------------------------------------------------

std::string AbsolutePath(const std::string& p) { return std::filesystem::absolute(p).lexically_normal().string(); }

void PrintModel(const Scenario& s, YamlWriteArchive& a) {
  std::string path = AbsolutePath(s.model_file);
  if (!s.model_overrides.empty()) {
    a.Comment("the model: " + path + " with the overrides");
    for (const io::ConfigOverride& o : s.model_overrides) a.Comment("  model." + o.key + "=" + o.value);
    a.Comment("resolved into model.yaml beside this file");
    path = "model.yaml";
  }
  a.Visit(Key("model", &path));
}

void PrintEnvironment(const Scenario& s, YamlWriteArchive& a) {
  EnvironmentConfig e = s.environment;
  if (e.gravity == s.model.units.standard_gravity) e.gravity = std::nan("");  // "standard"
  a.Visit(Key("environment", &e));
}

void PrintModes(const Scenario& s, YamlWriteArchive& a) {
  if (s.simulation) return;  // the modal analysis' (CheckModalOnly)
  ModesConfig m = s.modes;
  ModesKeys keys{m, InLaboratory(s)};
  a.Visit(Key("modes", &keys));
}

void PrintReference(const Scenario& s, YamlWriteArchive& a) {
  if (!s.reference || s.simulation) return;
  std::string path = AbsolutePath(s.reference_file);
  a.Visit(Key("reference", &path));
}

void PrintSimulation(const Scenario& s, YamlWriteArchive& a) {
  if (!s.simulation) return;
  SimulationConfig c = *s.simulation;
  SimulationKeys keys{c, s.environment.type};
  a.Visit(Key("simulation", &keys));
}

void PrintManeuver(const Scenario& s, YamlWriteArchive& a) {
  ManeuverConfig m = s.maneuver;
  a.Visit(Key("maneuver", &m), s.simulation.has_value());  // a maneuver needs a simulation section
}

void PrintActuation(const Scenario& s, YamlWriteArchive& a) {
  ActuationKeys keys;
  for (const maneuver::SchemeSpec& sc : s.actuation.schemes) keys.schemes.push_back(ToKeys(sc, s.model));
  a.Visit(Key("actuation", &keys), !keys.schemes.empty());
}

void PrintOutput(const Scenario& s, YamlWriteArchive& a) {
  if (!s.pictures) return;
  PicturesConfig p = *s.pictures;
  std::vector<SensorConfig> sensors = s.sensors;
  std::vector<PointingConfig> pointing = s.pointing;
  std::vector<model::LoadStationConfig> loads = s.loads;
  OutputKeys keys{p, PicturesUse(s), sensors, pointing, loads};
  a.Visit(Key("output", &keys));
}

/// A top-level key: whether it must be given, how it is read (from its node) and printed.
struct Section {
  const char* key;
  bool required;
  void (*read)(const ConfigNode& node, Scenario& s, BuildCache* cache);
  void (*print)(const Scenario& s, YamlWriteArchive& a);
};

// In the order read (each may use the ones before it) and printed.
constexpr Section kSections[] = {
    {"model", true, ReadModel, PrintModel},
    {"environment", true, ReadEnvironment, PrintEnvironment},
    {"modes", false, ReadModes, PrintModes},
    {"reference", false, ReadReference, PrintReference},
    {"simulation", false, ReadSimulation, PrintSimulation},
    {"maneuver", false, ReadManeuver, PrintManeuver},
    {"actuation", false, ReadActuation, PrintActuation},
    {"output", false, ReadOutput, PrintOutput},
};

/// A moment-driven quasi-modal run counts the six rigid pre-maneuver modes in simulation.modes:
/// it needs at least one more (a prescribed drive counts clamped appendage modes, all flexible).
void CheckModesLeaveAFlexibleMode(const ConfigNode& root, const Scenario& s) {
  if (!s.simulation || s.simulation->equations != SimulationConfig::Equations::kQuasiModal) return;
  const int modes = s.simulation->modes;
  if (modes < 1 || modes > 6) return;
  if (s.maneuver.type != ManeuverConfig::Type::kNone && s.maneuver.ResolvedDrive() == maneuver::Drive::kPrescribed)
    return;
  root["simulation"]["modes"].Fail("the quasi-modal modes include the six rigid ones: " + std::to_string(modes) +
                                       " leaves no flexible mode (no vibration to compute)",
                                   std::to_string(modes),
                                   "7 to 2000 (the six rigid modes and at least one flexible one), or 0 (20)");
}

// The sections only the modal analysis reads (a scenario without a simulation section).
void CheckModalOnly(const ConfigNode& root, const Scenario& s) {
  if (!s.simulation) return;
  if (root.Has("modes"))
    root["modes"].Fail("the modes section is the modal analysis', which a scenario with a simulation section does "
                       "not run",
                       "", "remove the section; a simulation's mode count is simulation.modes");
  if (root.Has("reference"))
    root["reference"].Fail("the paper's values are shown beside the modal analysis, which a scenario with a "
                           "simulation section does not run",
                           root["reference"].IsScalar() ? root["reference"].Scalar() : "", "remove the key");
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<io::ConfigOverride>& overrides, BuildCache* cache) {
  // `model.KEY` overrides change the model file's tree (docs/config.md, "Overrides").
  Scenario s;
  s.file = path;
  std::vector<io::ConfigOverride> own;
  for (const io::ConfigOverride& o : overrides) {
    if (io::IsAtOrBelow(o.key, "model") && o.key != "model") {
      io::ConfigOverride m = o;
      m.key = o.key.substr(o.key[5] == '.' ? 6 : 5);
      if (o.key[5] != '.')  // model[0]: the scenario's model is a file name, not a list
        throw InputError(o.origin, o.key, "the model is a file: its keys are set as model.KEY", o.key,
                         "model=FILE, or model.KEY.PATH (a key of the model file)");
      s.model_overrides.push_back(std::move(m));
    } else {
      own.push_back(o);
    }
  }
  const ConfigNode root = ConfigNode::Load(path, own);
  std::vector<std::string> keys;
  for (const Section& section : kSections) keys.push_back(section.key);
  root.ExpectMap(keys);
  for (const Section& section : kSections)
    if (section.required || root.Has(section.key)) section.read(root[section.key], s, cache);
  CheckModesLeaveAFlexibleMode(root, s);
  CheckModalOnly(root, s);
  return s;
}

std::string PrintScenario(const Scenario& s) {
  YamlWriteArchive a(0);
  a.Comment("scole-sim: the resolved scenario of " + AbsolutePath(s.file) + " (defaults filled in)");
  for (const Section& section : kSections) section.print(s, a);
  return a.text();
}

}  // namespace scole::sim
