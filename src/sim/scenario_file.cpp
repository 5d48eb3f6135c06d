#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>

#include "io/yaml_reader.hpp"
#include "scole/io/hdf5_results.hpp"
#include "scole/io/model_file.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::sim {

using io::detail::YamlReader;

const char* ToString(SimulationConfig::Equations e) {
  switch (e) {
    case SimulationConfig::Equations::kNonlinear: return "nonlinear";
    case SimulationConfig::Equations::kFirstOrder: return "first_order";
    case SimulationConfig::Equations::kQuasiModal: return "quasi_modal";
  }
  return "?";
}

const char* ToString(EnvironmentType t) {
  switch (t) {
    case EnvironmentType::kSpace: return "space";
    case EnvironmentType::kOrbit: return "orbit";
    case EnvironmentType::kLaboratory: return "laboratory";
  }
  return "?";
}

namespace {

std::vector<double> Doubles(const YamlReader& r) {
  r.ExpectSequence();
  std::vector<double> v;
  for (std::size_t i = 0; i < r.size(); ++i) v.push_back(r.At(i).AsDouble());
  return v;
}

PaperReference LoadReference(const std::string& path, const model::ModelSpec& model,
                             const YamlReader& from) {
  const YamlReader r = YamlReader::Load(path);
  r.ExpectMap({"source", "units", "total_mass", "center_of_mass", "sagged_center_of_mass",
               "inertia_about_joint", "frequencies_hz"});
  const std::string units = r["units"].AsString();
  if (units != model.units.name)
    from.Fail("the reference values are in other units than the model", units, model.units.name);
  PaperReference p;
  p.source = r["source"].AsString();
  if (r.Has("total_mass")) p.total_mass = r["total_mass"].Positive();
  if (r.Has("center_of_mass")) p.center_of_mass = r["center_of_mass"].AsVec3();
  if (r.Has("sagged_center_of_mass")) p.sagged_center_of_mass = r["sagged_center_of_mass"].AsVec3();
  if (r.Has("inertia_about_joint")) {
    const YamlReader I = r["inertia_about_joint"];
    I.ExpectSequence();
    if (I.size() != 3) I.Fail("expected three rows", std::to_string(I.size()) + " rows", "a 3x3 matrix");
    Mat3 m;
    for (int i = 0; i < 3; ++i) m.row(i) = I.At(i).AsVec3().transpose();
    p.inertia_about_joint = m;
  }
  if (r.Has("frequencies_hz")) {
    const YamlReader f = r["frequencies_hz"];
    f.ExpectMap({"laboratory", "space"});
    if (f.Has("laboratory")) p.frequencies_laboratory = Doubles(f["laboratory"]);
    if (f.Has("space")) p.frequencies_space = Doubles(f["space"]);
  }
  return p;
}

// --- output: the pictures' options (pictures.hpp; docs/config.md, "Pictures: output") -------

// Instants of a picture sequence: numbers >= 0, at most PicturesConfig::kMaxInstants.
std::vector<double> PictureTimes(const YamlReader& r) {
  r.ExpectSequence();
  if (r.size() > std::size_t(PicturesConfig::kMaxInstants))
    r.Fail("too many instants", std::to_string(r.size()), "at most " + std::to_string(PicturesConfig::kMaxInstants));
  std::vector<double> t;
  for (std::size_t i = 0; i < r.size(); ++i) t.push_back(r.At(i).Positive(true));
  return t;
}

// A direction in the body frame: x, y, z, -x, -y, -z, or a non-zero [x, y, z] (normalised).
Vec3 PictureDirection(const YamlReader& r) {
  if (r.node().IsScalar()) {
    const std::string a = r.AsChoice({"x", "y", "z", "-x", "-y", "-z"});
    const Vec3 e = a.back() == 'x' ? Vec3::UnitX() : a.back() == 'y' ? Vec3::UnitY() : Vec3::UnitZ();
    return a.front() == '-' ? Vec3(-e) : e;
  }
  const Vec3 v = r.AsVec3();
  if (v.norm() == 0) r.Fail("zero direction", "[0, 0, 0]", "a non-zero [x, y, z], or x, y, z, -x, -y, -z");
  return v.normalized();
}

// An image side [px] from PicturesConfig::kMinSize to kMaxSize.
int PictureSize(const YamlReader& r, const char* key, int def) {
  const int v = r.Get(key, def);
  if (v < PicturesConfig::kMinSize || v > PicturesConfig::kMaxSize)
    r[key].Fail("image size out of range", std::to_string(v),
                "an integer from " + std::to_string(PicturesConfig::kMinSize) + " to " +
                    std::to_string(PicturesConfig::kMaxSize) + " px");
  return v;
}

// A view direction and an up direction not parallel to it (`view`, `up` of a map).
void PictureLook(const YamlReader& r, Vec3& view, Vec3& up) {
  if (r.Has("view")) view = PictureDirection(r["view"]);
  if (r.Has("up")) up = PictureDirection(r["up"]);
  if (view.cross(up).norm() < 1e-6)
    (r.Has("up") ? r["up"] : r).Fail("the up direction is parallel to the view direction", "",
                                     "a direction not parallel to 'view'");
}

PicturesConfig::Timelapse LoadTimelapse(const YamlReader& r) {
  r.ExpectMap({"times", "amplification", "view", "up", "width", "height"});
  PicturesConfig::Timelapse t;
  if (r.Has("times")) t.times = PictureTimes(r["times"]);
  if (r.Has("amplification")) t.amplification = r["amplification"].Positive(true);
  PictureLook(r, t.view, t.up);
  t.width = PictureSize(r, "width", t.width);
  t.height = PictureSize(r, "height", t.height);
  if (t.times.size() * std::size_t(t.width) > std::size_t(PicturesConfig::kMaxCompositeWidth))
    r["times"].Fail("the composite picture would be too wide",
                    std::to_string(t.times.size()) + " instants x " + std::to_string(t.width) + " px",
                    "instants x width <= " + std::to_string(PicturesConfig::kMaxCompositeWidth) + " px");
  return t;
}

PicturesConfig::Frames LoadFrames(const YamlReader& r) {
  r.ExpectMap({"times", "amplification", "width", "height"});
  PicturesConfig::Frames f;
  if (r.Has("times")) f.times = PictureTimes(r["times"]);
  if (r.Has("amplification")) f.amplification = r["amplification"].Positive(true);
  f.width = PictureSize(r, "width", f.width);
  f.height = PictureSize(r, "height", f.height);
  return f;
}

// output.modes: the modal job's mode-shape pictures.
PicturesConfig::Modes LoadModePictures(const YamlReader& r) {
  r.ExpectMap({"count", "amplification", "view", "up", "width", "height", "frames"});
  using Modes = PicturesConfig::Modes;
  Modes m;
  m.count = r.Get("count", m.count);
  if (m.count < 0 || m.count > Modes::kMaxCount)
    r["count"].Fail("out of range", std::to_string(m.count),
                    "an integer from 0 (no mode pictures) to " + std::to_string(Modes::kMaxCount));
  if (r.Has("amplification")) {
    m.amplification = r["amplification"].Positive();
    if (m.amplification > 1)
      r["amplification"].Fail("out of range", r["amplification"].node().Scalar(),
                              "a fraction of the structure's size, > 0 and <= 1");
  }
  PictureLook(r, m.view, m.up);
  m.width = PictureSize(r, "width", m.width);
  m.height = PictureSize(r, "height", m.height);
  m.frames = r.Get("frames", m.frames);
  const int rows = (m.count + Modes::kColumns - 1) / Modes::kColumns;
  if (rows * m.height > PicturesConfig::kMaxCompositeWidth)  // only with a count given (12: 3 rows fit)
    r["count"].Fail("the composite picture would be too tall",
                    std::to_string(rows) + " rows x " + std::to_string(m.height) + " px",
                    "rows of " + std::to_string(Modes::kColumns) + " modes x height <= " +
                        std::to_string(PicturesConfig::kMaxCompositeWidth) + " px");
  return m;
}

PicturesConfig LoadPictures(const YamlReader& r) {
  r.ExpectMap({"plots", "paraview", "paraview_step", "hdf5", "timelapse", "frames", "modes"});
  PicturesConfig c;
  c.plots = r.Get("plots", c.plots);
  c.hdf5 = r.Get("hdf5", c.hdf5);
  if (c.hdf5 && !io::Hdf5Available())
    r["hdf5"].Fail("this scole-sim was built without HDF5", "true", "false, or a build with libhdf5-dev");
  c.paraview = r.Get("paraview", c.paraview);
  if (r.Has("paraview_step")) c.paraview_step = r["paraview_step"].Positive(true);
  if (r.Has("timelapse")) c.timelapse = LoadTimelapse(r["timelapse"]);
  if (r.Has("frames")) c.frames = LoadFrames(r["frames"]);
  if (r.Has("modes")) c.modes = LoadModePictures(r["modes"]);
  return c;
}

}  // namespace

namespace {

// A direction: x, y, z, -x, -y, -z or a non-zero vector; returned unit.
Vec3 Direction(const YamlReader& r) {
  if (r.node().IsScalar()) {
    const std::string a = r.AsChoice({"x", "y", "z", "-x", "-y", "-z"});
    const double sign = a[0] == '-' ? -1.0 : 1.0;
    const char c = a.back();
    return sign * (c == 'x' ? Vec3::UnitX() : c == 'y' ? Vec3::UnitY() : Vec3::UnitZ());
  }
  const Vec3 v = r.AsVec3();
  if (v.norm() == 0) r.Fail("zero direction", "[0, 0, 0]", "a non-zero vector or x, y, z, -x, -y, -z");
  return v.normalized();
}

// actuation: {schemes: [{name, type: shuttle|distributed|discrete, shuttle_actuators, actuators}]}
ActuationConfig ReadActuation(const YamlReader& r, const Scenario& s) {
  r.ExpectMap({"schemes"});
  const YamlReader list = r["schemes"];
  list.ExpectSequence();
  if (list.size() == 0 || list.size() > 20) list.Fail("1 to 20 schemes", std::to_string(list.size()));
  ActuationConfig a;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlReader e = list.At(i);
    e.ExpectMap({"name", "type", "shuttle_actuators", "actuators"});
    maneuver::SchemeSpec sc;
    sc.name = e["name"].AsString();
    for (const auto& prev : a.schemes)
      if (prev.name == sc.name) e["name"].Fail("duplicate scheme name", sc.name, "a name used once");
    const std::string t = e["type"].AsChoice({"shuttle", "distributed", "discrete"});
    sc.type = t == "shuttle"       ? maneuver::SchemeSpec::Type::kShuttle
              : t == "distributed" ? maneuver::SchemeSpec::Type::kDistributed
                                   : maneuver::SchemeSpec::Type::kDiscrete;
    if (sc.type != maneuver::SchemeSpec::Type::kDiscrete) {
      for (const char* k : {"shuttle_actuators", "actuators"})
        if (e.Has(k)) e[k].Fail("only for type: discrete", "", "remove the key");
    } else {
      using A = maneuver::Actuator;
      if (e.Get("shuttle_actuators", false))  // three forces at O and three moments on the body
        for (int k = 0; k < 6; ++k)
          sc.actuators.push_back({std::string(k < 3 ? "shuttle_f" : "shuttle_m") + "xyz"[k % 3],
                                  k < 3 ? A::Kind::kForce : A::Kind::kMoment, Vec3::Zero(), Vec3::Unit(k % 3)});
      if (e.Has("actuators")) {
        const YamlReader al = e["actuators"];
        al.ExpectSequence();
        for (std::size_t j = 0; j < al.size(); ++j) {
          const YamlReader u = al.At(j);
          u.ExpectMap({"name", "point", "force", "moment"});
          A act;
          if (u.Has("force") == u.Has("moment")) u.Fail("an actuator has either 'force' or 'moment'", "", "force: DIRECTION at a point, or moment: AXIS");
          act.kind = u.Has("force") ? A::Kind::kForce : A::Kind::kMoment;
          act.direction = Direction(u[u.Has("force") ? "force" : "moment"]);
          if (act.kind == A::Kind::kForce) {
            const std::string p = u["point"].AsString();
            const model::PointSpec* ps = s.model.FindPoint(p);
            if (!ps) u["point"].Fail("unknown point", p, "a name under the model's 'points'");
            act.point = ps->x;
          } else if (u.Has("point")) {
            u["point"].Fail("a moment acts on the reference body as a whole", "", "remove 'point'");
          }
          act.name = u.Get("name", sc.name + "_" + std::to_string(j));
          sc.actuators.push_back(act);
        }
      }
      if (sc.actuators.empty()) e.Fail("a discrete scheme needs actuators", "", "shuttle_actuators: true and/or actuators: [...]");
      // The commands must be able to produce any force and moment the maneuver needs (the
      // resultant of a force d at p is [d; p x d], of a moment [0; d]).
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
        (e.Has("actuators") ? e["actuators"] : e)
            .Fail("the actuators cannot produce every force and moment the maneuver needs",
                  "rank " + std::to_string(lu.rank()) + " of 6",
                  "forces and moments whose resultants span all six directions (e.g. shuttle_actuators: true)");
    }
    if (sc.type != maneuver::SchemeSpec::Type::kShuttle && s.environment.type != EnvironmentType::kSpace)
      e["type"].Fail(std::string("forces on the appendage are built for free space (in ") +
                         ToString(s.environment.type) + " the maneuver's moment acts on the body)",
                     t, "shuttle, or environment.type: space");
    a.schemes.push_back(sc);
  }
  if (s.maneuver.type == ManeuverConfig::Type::kNone) r.Fail("actuation schemes need a maneuver");
  return a;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<io::ConfigOverride>& overrides, BuildCache* cache) {
  const YamlReader root = YamlReader::Load(path, overrides);
  root.ExpectMap({"model", "environment", "modes", "reference", "simulation", "maneuver", "actuation", "output"});
  Scenario s;
  s.file = path;
  const YamlReader mr = root["model"];
  s.model_file = io::detail::Resolve(path, mr.AsString());
  try {
    // With a cache: parsed once per model file text (a sweep's cases name the same file).
    std::ifstream in(s.model_file, std::ios::binary);
    if (cache && in) {
      s.model_key = s.model_file + '\n' + std::string(std::istreambuf_iterator<char>(in), {});
      s.model = *cache->Get<model::ModelSpec>(
          s.model_key, [&] { return std::make_shared<const model::ModelSpec>(io::LoadModel(s.model_file)); });
    } else {
      s.model = io::LoadModel(s.model_file);
    }
  } catch (const InputError& e) {
    // A missing model file is the scenario's mistake: say where it was named.
    if (e.where().line == 0 && e.key().empty())
      mr.Fail(std::string("cannot load the model: ") + e.what(), mr.AsString(), "a path relative to the scenario file");
    throw;
  }

  const YamlReader env = root["environment"];
  env.ExpectMap({"type", "gravity", "altitude", "eccentricity", "attitude"});
  const std::string type = env["type"].AsChoice({"space", "orbit", "laboratory"});
  s.environment.type = type == "space" ? EnvironmentType::kSpace
                       : type == "orbit" ? EnvironmentType::kOrbit
                                         : EnvironmentType::kLaboratory;
  s.environment.gravity = 0;
  if (s.environment.type == EnvironmentType::kLaboratory) {
    s.environment.gravity = s.model.units.standard_gravity;
    if (env.Has("gravity")) {
      const YamlReader g = env["gravity"];
      if (g.node().IsScalar() && g.node().Scalar() == "standard")
        s.environment.gravity = s.model.units.standard_gravity;
      else
        s.environment.gravity = g.Positive();
    }
    if (!s.model.suspension)
      env["type"].Fail("the laboratory environment needs a model with a 'suspension' section", type,
                       "space, or a model with a suspension");
  } else if (env.Has("gravity")) {
    env["gravity"].Fail("gravity is only used in the laboratory environment", "", "remove the key");
  }
  if (s.environment.type == EnvironmentType::kOrbit) {
    s.environment.altitude = env["altitude"].Positive();
    if (env.Has("eccentricity")) s.environment.eccentricity = env["eccentricity"].Positive(true);
    if (s.environment.eccentricity >= 1)
      env["eccentricity"].Fail("not a closed orbit", std::to_string(s.environment.eccentricity), "0 <= e < 1");
    if (env.Has("attitude")) s.environment.attitude = env["attitude"].AsChoice({"lvlh", "inertial"});
  } else {
    for (const char* k : {"altitude", "eccentricity", "attitude"})
      if (env.Has(k)) env[k].Fail("only used in the orbit environment", "", "remove the key, or type: orbit");
  }

  if (root.Has("modes")) {
    const YamlReader m = root["modes"];
    m.ExpectMap({"count", "preload", "rigid_gravity", "rotation_coupling"});
    s.modes.count = m.Get("count", s.modes.count);
    if (s.modes.count < 1 || s.modes.count > 500)
      m["count"].Fail("out of range", std::to_string(s.modes.count), "an integer from 1 to 500");
    s.modes.preload = m.Get("preload", true);
    s.modes.rigid_gravity = m.Get("rigid_gravity", true);
    s.modes.rotation_coupling = m.Get("rotation_coupling", true);
  }
  if (root.Has("simulation")) {
    const YamlReader r = root["simulation"];
    r.ExpectMap({"equations", "modes", "stiffening", "duration", "output_step", "damping_ratio",
                 "solver", "initial", "export_matrices_at", "cable_modes", "eigenvalues_at",
                 "eigen_count"});
    SimulationConfig c;
    if (r.Has("equations")) {
      const std::string e = r["equations"].AsChoice({"nonlinear", "first_order", "quasi_modal"});
      c.equations = e == "nonlinear" ? SimulationConfig::Equations::kNonlinear
                    : e == "first_order" ? SimulationConfig::Equations::kFirstOrder
                                         : SimulationConfig::Equations::kQuasiModal;
    }
    c.modes = r.Get("modes", c.modes);
    if (c.modes < 0 || c.modes > 2000) r["modes"].Fail("out of range", std::to_string(c.modes), "0 to 2000");
    c.cable_modes = r.Get("cable_modes", c.cable_modes);
    if (c.cable_modes < 0 || c.cable_modes > 500)
      r["cable_modes"].Fail("out of range", std::to_string(c.cable_modes), "0 (every FE DOF) to 500");
    if (r.Has("cable_modes") && s.environment.type != EnvironmentType::kLaboratory)
      r["cable_modes"].Fail("only used in the laboratory environment", "", "remove the key");
    if (r.Has("stiffening"))
      c.consistent_stiffening = r["stiffening"].AsChoice({"consistent", "conventional"}) == "consistent";
    if (r.Has("duration")) c.duration = r["duration"].Positive();
    if (r.Has("output_step")) c.output_step = r["output_step"].Positive();
    if (r.Has("damping_ratio")) c.damping_ratio = r["damping_ratio"].Positive(true);
    if (c.damping_ratio >= 1) r["damping_ratio"].Fail("out of range", std::to_string(c.damping_ratio), "0 <= ratio < 1");
    if (r.Has("solver")) {
      const YamlReader v = r["solver"];
      v.ExpectMap({"method", "rtol", "atol", "max_order"});
      if (v.Has("method")) c.method = v["method"].AsChoice({"bdf", "adams"});
      if (v.Has("rtol")) c.rtol = v["rtol"].Positive();
      if (c.rtol >= 1) v["rtol"].Fail("out of range", std::to_string(c.rtol), "0 < rtol < 1");
      if (v.Has("atol")) c.atol = v["atol"].Positive();
      c.max_order = v.Get("max_order", 0);
      if (c.max_order < 0 || c.max_order > 12) v["max_order"].Fail("out of range", std::to_string(c.max_order), "0 (default) to 12");
    }
    if (r.Has("initial")) {
      const YamlReader v = r["initial"];
      v.ExpectMap({"angular_velocity", "mode_amplitude"});
      if (v.Has("angular_velocity")) c.initial_angular_velocity = v["angular_velocity"].AsVec3();
      if (v.Has("mode_amplitude")) c.initial_mode_amplitude = v["mode_amplitude"].AsDouble();
    }
    if (r.Has("export_matrices_at")) {
      const YamlReader ex = r["export_matrices_at"];
      ex.ExpectSequence();
      for (std::size_t i = 0; i < ex.size(); ++i) {
        c.export_times.push_back(ex.At(i).Positive(true));
        if (c.export_times.size() > 100) ex.Fail("too many export times", std::to_string(ex.size()), "at most 100");
      }
    }
    if (r.Has("eigenvalues_at")) {
      const YamlReader ev = r["eigenvalues_at"];
      ev.ExpectSequence();
      for (std::size_t i = 0; i < ev.size(); ++i) c.eigen_times.push_back(ev.At(i).Positive(true));
      if (c.eigen_times.size() > 200) ev.Fail("too many times", std::to_string(ev.size()), "at most 200");
      if (c.equations == SimulationConfig::Equations::kNonlinear && s.environment.type == EnvironmentType::kSpace)
        ev.Fail("eigenvalues are those of the first-order equations", "",
                "equations: first_order or quasi_modal (in orbit and the laboratory: linearised from the nonlinear ones)");
    }
    c.eigen_count = r.Get("eigen_count", c.eigen_count);
    if (c.eigen_count < 1 || c.eigen_count > 500)
      r["eigen_count"].Fail("out of range", std::to_string(c.eigen_count), "1 to 500");
    if (s.environment.type != EnvironmentType::kSpace && c.consistent_stiffening)
      r["stiffening"].Fail(std::string("consistent stiffening is built for the free-space first-order equations; in ") +
                               ToString(s.environment.type) +
                               " the equations come from the nonlinear ones, whose appendage is linear"
                               " (the laboratory keeps the preload of the hanging state)",
                           "consistent", "conventional, or environment.type: space");
    if (s.environment.type != EnvironmentType::kSpace && c.equations == SimulationConfig::Equations::kQuasiModal)
      (r.Has("equations") ? r["equations"] : r)
          .Fail(std::string("the quasi-modal form runs in free space (in ") + ToString(s.environment.type) +
                    ", first_order integrates the linearised equations in the reduced coordinates of "
                    "simulation.modes and cable_modes)",
                ToString(c.equations), "equations: nonlinear or first_order, or environment.type: space");

    s.simulation = c;
  }
  if (root.Has("maneuver")) {
    const YamlReader r = root["maneuver"];
    r.ExpectMap({"type", "motion", "axis", "angle_deg", "distance", "max_moment", "max_force", "actuator_rate",
                 "sample_period", "duration", "about", "table"});
    ManeuverConfig& m = s.maneuver;
    if (r.Has("motion")) m.translation = r["motion"].AsChoice({"rotation", "translation"}) == "translation";
    const std::string t = r["type"].AsChoice({"none", "bang_bang", "cycloid", "table"});
    m.type = t == "none"        ? ManeuverConfig::Type::kNone
             : t == "bang_bang" ? ManeuverConfig::Type::kBangBang
             : t == "cycloid"   ? ManeuverConfig::Type::kCycloid
                                : ManeuverConfig::Type::kTable;
    if (m.type != ManeuverConfig::Type::kNone) {
      m.axis = Direction(r["axis"]);
      constexpr double kDeg = 3.14159265358979323846 / 180;
      if (m.translation && m.type == ManeuverConfig::Type::kTable)
        r["type"].Fail("a translation is bang_bang or cycloid", "table", "bang_bang or cycloid");
      if (m.translation) {  // Eq. 61: the same profiles in distance and force
        m.angle = r["distance"].AsDouble();
        if (m.angle == 0) r["distance"].Fail("zero distance", "0", "a non-zero distance");
        for (const char* k : {"angle_deg", "max_moment"})
          if (r.Has(k)) r[k].Fail("a translation has distance and max_force", "", "distance, max_force");
      } else if (r.Has("distance") || r.Has("max_force")) {
        r[r.Has("distance") ? "distance" : "max_force"].Fail("only for motion: translation", "", "angle_deg, max_moment");
      }
      if (m.translation) {
      } else if (m.type == ManeuverConfig::Type::kTable) {
        // Rows [time s, angle deg], times strictly increasing.
        const YamlReader tab = r["table"];
        tab.ExpectSequence();
        if (tab.size() < 2) tab.Fail("a table needs at least two rows", std::to_string(tab.size()), "rows [time, angle_deg]");
        for (std::size_t i = 0; i < tab.size(); ++i) {
          const YamlReader row = tab.At(i);
          row.ExpectSequence();
          if (row.size() != 2) row.Fail("a row is [time, angle_deg]", std::to_string(row.size()) + " numbers", "2 numbers");
          const double ti = row.At(0).Positive(true);
          if (!m.table_time.empty() && ti <= m.table_time.back())
            row.At(0).Fail("times must increase strictly", std::to_string(ti), "a time after " + std::to_string(m.table_time.back()));
          m.table_time.push_back(ti);
          m.table_angle.push_back(row.At(1).AsDouble() * kDeg);
        }
        m.angle = m.table_angle.back() - m.table_angle.front();
      } else {
        m.angle = r["angle_deg"].AsDouble() * kDeg;
        if (m.angle == 0) r["angle_deg"].Fail("zero angle", "0", "a non-zero angle");
      }
      if (m.type == ManeuverConfig::Type::kTable) {
      } else if (m.type == ManeuverConfig::Type::kBangBang) {
        m.max_moment = r[m.translation ? "max_force" : "max_moment"].Positive();
        if (r.Has("actuator_rate")) m.actuator_rate = r["actuator_rate"].Positive(true);
        if (r.Has("sample_period")) m.sample_period = r["sample_period"].Positive();
      } else {
        m.duration = r["duration"].Positive();
      }
      m.about = r.Get("about", std::string("center_of_mass"));
      if (s.environment.type == EnvironmentType::kLaboratory &&
          (!s.model.suspension || m.about != s.model.suspension->joint.point))
        (r.Has("about") ? r["about"] : r).Fail("in the laboratory the maneuver turns the article about the joint",
                                               m.about, s.model.suspension ? s.model.suspension->joint.point : "the joint");
      if (m.about != "center_of_mass" && !s.model.FindPoint(m.about))
        r["about"].Fail("unknown point", m.about, "center_of_mass or a name under the model's 'points'");
    }
    if (r.Has("sample_period") && m.type != ManeuverConfig::Type::kBangBang)
      r["sample_period"].Fail("discrete-time switching is a bang-bang option", "", "type: bang_bang");
    if (m.translation && s.environment.type != EnvironmentType::kSpace)
      r["motion"].Fail("translations are built for free space (the hanging article only turns about its joint)",
                       "translation", "rotation, or environment.type: space");
    if (m.translation && s.simulation && s.simulation->equations == SimulationConfig::Equations::kNonlinear)
      r["motion"].Fail("translations run with the first-order equations", "translation",
                       "simulation.equations: first_order or quasi_modal");
    if (!s.simulation) r.Fail("a maneuver needs a 'simulation' section");
  }
  if (root.Has("actuation")) s.actuation = ReadActuation(root["actuation"], s);
  if (root.Has("reference")) {
    const YamlReader r = root["reference"];
    const std::string ref_file = io::detail::Resolve(path, r.AsString());
    s.reference_file = ref_file;
    try {
      s.reference = LoadReference(ref_file, s.model, r);
    } catch (const InputError& e) {
      if (e.where().line == 0 && e.key().empty())
        r.Fail(std::string("cannot load the reference values: ") + e.what(), r.AsString(),
               "a path relative to the scenario file");
      throw;
    }
  }
  if (root.Has("output")) s.pictures = LoadPictures(root["output"]);
  return s;
}

}  // namespace scole::sim
