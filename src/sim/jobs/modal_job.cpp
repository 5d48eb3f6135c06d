// The structural job: mass properties, the static equilibrium under gravity (laboratory) and
// the natural modes, each beside the paper's values.
#include "scole/sim/modal_job.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "build_stage.hpp"
#include "record.hpp"
#include "scole/core/format.hpp"
#include "scole/math/skew.hpp"
#include "scole/model/modes.hpp"
#include "scole/model/statics.hpp"
#include "scole/sim/pictures.hpp"

namespace scole::sim {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
const char* const kAxes[3] = {"x", "y", "z"};

double PercentDiff(double model, double paper) {
  return paper != 0 ? 100.0 * (model - paper) / paper : std::nan("");
}

// A row "name  model  paper  diff%" for the console.
std::string Row(const std::string& name, double model, std::optional<double> paper, const char* f = "%12.5f") {
  std::string s = name;
  s.resize(28, ' ');
  s += Fmt(f, model);
  if (paper) {
    s += Fmt(f, *paper);
    const double d = PercentDiff(model, *paper);
    s += std::isfinite(d) ? Fmt("%9.2f %%", d) : std::string("        -");
  }
  return s + "\n";
}

std::optional<double> Component(const std::optional<Vec3>& v, int i) {
  return v ? std::optional<double>((*v)[i]) : std::nullopt;
}

Vec3 JointPoint(const Scenario& s, const model::Spacecraft& sc) {
  if (sc.suspended()) return sc.pivot();
  if (s.model.suspension) return s.model.FindPoint(s.model.suspension->joint.point)->x;
  return Vec3::Zero();
}

void ModelJson(const Scenario& s, const model::Spacecraft& sc, io::Json& j) {
  j["units"] = s.model.units.name;
  j["scenario"] = s.file;
  j["environment"] = ToString(s.environment.type);
  io::Json& jm = j["model"];
  jm["name"] = s.model.name;
  jm["file"] = s.model_file;
  jm["nodes"] = sc.mesh().num_nodes();
  jm["elements"] = static_cast<int>(sc.mesh().elements.size());
  jm["dof"] = sc.num_hybrid();
  jm["refinement"] = s.model.refinement;
}

/// The column heads of the report's tables: "model", and "paper diff" only with a reference.
std::string Heads(const PaperReference* ref) {
  return ref ? "       model       paper     diff" : "       model";
}

// The mass properties (undeformed; without the cable, which a suspended model has), and the
// inertia about the joint B in the laboratory (or where the paper's reference gives it),
// about the centre of mass elsewhere.
void MassProperties(const Scenario& s, const model::Spacecraft& sc, const PaperReference* ref, std::ostringstream& rep,
                    io::Json& j) {
  const model::MassProperties mp = sc.Mass();
  const Vec3 joint = JointPoint(s, sc);
  const Mat3 I_joint = mp.InertiaAbout(joint);
  const std::string& L = s.model.units.length;
  const std::string& Mu = s.model.units.mass;
  const bool about_joint = sc.suspended() || (ref && ref->inertia_about_joint);
  std::string title = std::string("Mass properties (undeformed") + (s.model.suspension ? "; cable apart)" : ")");
  title.resize(41, ' ');
  rep << "\n" << title << Heads(ref) << "\n";
  rep << Row("total mass [" + Mu + "]", mp.mass, ref ? ref->total_mass : std::nullopt);
  for (int i = 0; i < 3; ++i)
    rep << Row(std::string("center of mass ") + kAxes[i] + " [" + L + "]", mp.center_of_mass[i],
               ref ? Component(ref->center_of_mass, i) : std::nullopt);
  const char* comp[6][2] = {{"xx", "00"}, {"yy", "11"}, {"zz", "22"}, {"xy", "01"}, {"xz", "02"}, {"yz", "12"}};
  const Mat3 I_shown = about_joint ? I_joint : mp.inertia_com;
  for (const auto& c : comp) {
    const int r = c[1][0] - '0', k = c[1][1] - '0';
    rep << Row(std::string(about_joint ? "I_B " : "I_cm ") + c[0] + " [" + Mu + "-" + L + "^2]", I_shown(r, k),
               ref && ref->inertia_about_joint ? std::optional<double>((*ref->inertia_about_joint)(r, k)) : std::nullopt,
               "%12.4f");
  }
  io::Json& jp = j["mass_properties"];
  jp["total_mass"] = mp.mass;
  jp["center_of_mass"] = mp.center_of_mass;
  jp["inertia_about_com"] = Mat(mp.inertia_com);
  jp["joint"] = joint;
  jp["inertia_about_joint"] = Mat(I_joint);
  jp["inertia_about_origin"] = Mat(mp.InertiaAbout(Vec3::Zero()));
  io::Json& parts = jp["parts"];
  for (const auto& g : sc.groups()) {
    const model::MassProperties pg = sc.MassOfGroup(g);
    if (pg.mass <= 0) continue;
    parts[g]["mass"] = pg.mass;
    parts[g]["center_of_mass"] = pg.center_of_mass;
  }
}

// The axial force range of each member group (tension +).
void AxialForces(const Scenario& s, const model::Spacecraft& sc, const model::GravityEquilibrium& eq,
                 std::ostringstream& rep, io::Json& jf) {
  std::vector<double> lo(sc.groups().size(), 1e300), hi(sc.groups().size(), -1e300);
  for (std::size_t e = 0; e < sc.mesh().elements.size(); ++e) {
    const auto& mem = s.model.members[sc.mesh().elements[e].member];
    std::size_t g = 0;
    for (std::size_t k = 0; k < sc.groups().size(); ++k)
      if (sc.groups()[k] == mem.group) {
        g = k;
        break;
      }
    lo[g] = std::min(lo[g], eq.axial_force[e]);
    hi[g] = std::max(hi[g], eq.axial_force[e]);
  }
  rep << "member axial force [" << s.model.units.force << "] (tension +)\n";
  for (std::size_t g = 0; g < sc.groups().size(); ++g) {
    if (lo[g] > hi[g]) continue;
    jf[sc.groups()[g]]["min"] = lo[g];
    jf[sc.groups()[g]]["max"] = hi[g];
    rep << "  " << sc.groups()[g] << ": " << Fmt("%.4g", lo[g]) << " .. " << Fmt("%.4g", hi[g]) << "\n";
  }
}

// The laboratory: the static equilibrium under gravity, and the stiffness about it.
SpMat Statics(const Scenario& s, const model::Spacecraft& sc, const PaperReference* ref, std::ostringstream& rep,
              io::Json& j) {
  const model::GravityEquilibrium eq = model::SolveGravityEquilibrium(sc, s.environment.gravity);
  model::LinearizationTerms terms;
  terms.preload = s.modes.terms.preload;
  terms.rigid_gravity = s.modes.terms.rigid_gravity;
  terms.rotation_coupling = s.modes.terms.rotation_coupling;
  const SpMat K = model::LinearizedStiffness(sc, eq, terms);
  const Vec3 d = eq.center_of_mass_sagged - eq.center_of_mass_undeformed;
  rep << "\nStatic equilibrium under gravity (g = " << Fmt("%.5f", s.environment.gravity) << " " << s.model.units.length
      << "/s^2)  " << Heads(ref) << "\n";
  for (int i = 0; i < 3; ++i)
    rep << Row(std::string("sagged center of mass ") + kAxes[i], eq.center_of_mass_sagged[i],
               ref ? Component(ref->sagged_center_of_mass, i) : std::nullopt);
  std::optional<Vec3> dref;
  if (ref && ref->sagged_center_of_mass && ref->center_of_mass) dref = *ref->sagged_center_of_mass - *ref->center_of_mass;
  for (int i = 0; i < 3; ++i) rep << Row(std::string("sag of the c.o.m. ") + kAxes[i], d[i], Component(dref, i), "%12.5f");
  for (int i = 0; i < 3; ++i)
    rep << Row(std::string("joint B ") + kAxes[i] + " [" + s.model.units.length + "]", eq.joint[i], std::nullopt);
  rep << Row("tilt of the plate [deg]", eq.tilt * kDeg, std::nullopt, "%12.4f");
  io::Json& js = j["static"];
  js["gravity"] = eq.gravity;
  js["center_of_mass"] = eq.center_of_mass_sagged;
  js["center_of_mass_undeformed"] = eq.center_of_mass_undeformed;
  js["center_of_mass_shift"] = d;
  js["joint"] = eq.joint;
  js["tilt_deg"] = eq.tilt * kDeg;
  js["joint_moment"] = eq.joint_moment;
  AxialForces(s, sc, eq, rep, js["axial_force"]);
  return K;
}

// modes.csv, the report's frequency table and summary.json's modes.
Table ModesTable(const model::Spacecraft& sc, const model::Modes& modes, const std::vector<double>* paper_f,
                 bool lab, std::ostringstream& rep) {
  rep << "\nNatural frequencies [Hz]" << (lab ? " (about the static equilibrium)" : " (free-free)")
      << (paper_f ? "   model       paper     diff" : "   model") << "   largest kinetic-energy share\n";
  Table t;
  t.name = "modes";
  Column& number = t.Add("mode", "", "%.0f");
  Column& freq = t.Add("frequency", "Hz");
  Column& paper = t.Add("paper", "Hz", "%.6g");
  Column& diff = t.Add("difference", "%", "%.4f");
  paper.blank_nan = diff.blank_nan = true;
  std::vector<Column*> shares;
  for (const auto& g : sc.groups()) shares.push_back(&t.Add("KE share " + g, "-", "%.6f"));
  for (int k = 0; k < modes.frequencies_hz.size(); ++k) {
    const double f = modes.frequencies_hz[k];
    std::optional<double> pf;
    if (paper_f && k < static_cast<int>(paper_f->size())) pf = (*paper_f)[k];
    Eigen::Index gmax = 0;
    modes.energy_shares.col(k).maxCoeff(&gmax);
    std::string line = Row("  mode " + std::to_string(k + 1), f, pf, "%12.4f");
    line.pop_back();
    rep << line << "   " << sc.groups()[gmax] << " " << Fmt("%.0f%%", 100 * modes.energy_shares(gmax, k)) << "\n";
    number.values.push_back(k + 1);
    freq.values.push_back(f);
    paper.values.push_back(pf ? *pf : std::nan(""));
    diff.values.push_back(pf ? PercentDiff(f, *pf) : std::nan(""));
    for (Eigen::Index g = 0; g < modes.energy_shares.rows(); ++g) shares[g]->values.push_back(modes.energy_shares(g, k));
  }
  return t;
}

void ModesJson(const model::Spacecraft& sc, const model::Modes& modes, const PaperReference* ref,
               const std::vector<double>* paper_f, io::Json& j) {
  io::Json& jmodes = j["modes"];
  jmodes["frequencies_hz"] = modes.frequencies_hz;
  jmodes["eigenvalues"] = modes.eigenvalues;
  io::Json& shares = jmodes["energy_shares"];
  for (std::size_t g = 0; g < sc.groups().size(); ++g)
    shares[sc.groups()[g]] = Vec(modes.energy_shares.row(static_cast<Eigen::Index>(g)).transpose());
  if (paper_f) {
    j["paper"]["source"] = ref->source;
    j["paper"]["frequencies_hz"] = *paper_f;
  }
}

// mode-shapes.csv: per mesh node its position and, per mode, the six components of u = T x
// (body axes; translations per unit modal coordinate [length/mass^0.5], rotations [rad/mass^0.5]).
Table ModeShapesTable(const Scenario& s, const model::Spacecraft& sc, const model::Modes& modes) {
  Table t;
  t.name = "mode-shapes";
  const std::string& L = s.model.units.length;
  const std::string per = "/" + s.model.units.mass + "^0.5";
  Column& node = t.Add("node", "", "%.0f");
  Column* pos[3] = {&t.Add("x", L, "%.10g"), &t.Add("y", L, "%.10g"), &t.Add("z", L, "%.10g")};
  const int nn = sc.mesh().num_nodes();
  for (int i = 0; i < nn; ++i) {
    node.values.push_back(i);
    for (int a = 0; a < 3; ++a) pos[a]->values.push_back(sc.mesh().nodes[i][a]);
  }
  const char* comp[6] = {"u_x", "u_y", "u_z", "theta_x", "theta_y", "theta_z"};
  for (Eigen::Index k = 0; k < modes.shapes.cols(); ++k) {
    const Vec u = sc.T() * modes.shapes.col(k);
    for (int c = 0; c < 6; ++c) {
      Column& col = t.Add("mode " + std::to_string(k + 1) + " " + comp[c], (c < 3 ? L : std::string("rad")) + per, "%.10g");
      for (int i = 0; i < nn; ++i) col.values.push_back(u[6 * i + c]);
    }
  }
  return t;
}

// The rigid directions of the modal effective mass (docs/theory.md, "Modal effective mass"):
// the full-DOF rigid field about p, n_full x 6 [translation x y z | rotation x y z]; in the
// laboratory the whole hanging structure (cable included, the fixed support excluded) moving
// with its support, free the free structure about its centre of mass.
Mat RigidDirections(const model::Spacecraft& sc, const Vec3& p) {
  Mat E = Mat::Zero(sc.num_full(), 6);
  auto put = [&](int dof, const Vec3& x) {
    E.block<3, 3>(dof, 0).setIdentity();
    E.block<3, 3>(dof, 3) = -math::Cross(x - p);
    E.block<3, 3>(dof + 3, 3).setIdentity();
  };
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if (sc.roles()[i] != model::NodeRole::kSupport) put(6 * i, sc.mesh().nodes[i]);
  put(sc.body_dof(), Vec3::Zero());
  return E;
}

// The reference point of the effective masses: the support (laboratory) or the centre of mass.
Vec3 EffectiveMassPoint(const model::Spacecraft& sc) {
  for (int i = 0; i < sc.mesh().num_nodes(); ++i)
    if (sc.roles()[i] == model::NodeRole::kSupport) return sc.mesh().nodes[i];
  return sc.Mass().center_of_mass;
}

// MEFFMASS: participation factors Gamma_kr = u_k^T M_full D_r (u_k = T phi_k, mass-normalised),
// effective masses Gamma_kr^2, their total D_r^T M_full D_r; summary.json and effective-mass.csv.
Table EffectiveMass(const Scenario& s, const model::Spacecraft& sc, const model::Modes& modes, io::Json& j) {
  const Vec3 p = EffectiveMassPoint(sc);
  const Mat D = RigidDirections(sc, p);
  const Mat MD = sc.full_mass() * D;
  const Mat U = sc.T() * modes.shapes;
  const Mat gamma = U.transpose() * MD;                 // modes x 6
  const Mat meff = gamma.cwiseAbs2();
  const Vec total = (D.transpose() * MD).diagonal();   // mass x3, inertia about p x3
  const Vec captured = meff.colwise().sum().transpose().cwiseQuotient(total);
  io::Json& je = j["effective_mass"];
  je["reference_point"] = p;
  je["directions"] = std::vector<std::string>{"Tx", "Ty", "Tz", "Rx", "Ry", "Rz"};
  je["total"] = total;
  je["captured"] = captured;
  je["participation"] = gamma;
  je["effective_mass"] = meff;
  Table t;
  t.name = "effective-mass";
  const std::string& L = s.model.units.length;
  const std::string& Mu = s.model.units.mass;
  t.Add("mode", "", "%.0f");
  t.Add("frequency", "Hz").values = std::vector<double>(modes.frequencies_hz.data(),
                                                          modes.frequencies_hz.data() + modes.frequencies_hz.size());
  const char* dir[6] = {"Tx", "Ty", "Tz", "Rx", "Ry", "Rz"};
  for (int r = 0; r < 6; ++r)
    t.Add(std::string("Gamma ") + dir[r], r < 3 ? Mu + "^0.5" : Mu + "^0.5 " + L, "%.10g").values =
        std::vector<double>(gamma.col(r).data(), gamma.col(r).data() + gamma.rows());
  for (int r = 0; r < 6; ++r)
    t.Add(std::string("meff ") + dir[r], r < 3 ? Mu : Mu + " " + L + "^2", "%.10g").values =
        std::vector<double>(meff.col(r).data(), meff.col(r).data() + meff.rows());
  for (int r = 0; r < 6; ++r) {
    Column& c = t.Add(std::string("cumulative share ") + dir[r], "-", "%.8f");
    double sum = 0;
    for (Eigen::Index k = 0; k < meff.rows(); ++k) c.values.push_back((sum += meff(k, r)) / total[r]);
  }
  for (Eigen::Index k = 0; k < meff.rows(); ++k) t.columns[0].values.push_back(k + 1);
  return t;
}

// The mode shapes as full-DOF nodal displacements u = T x (cable included), drawn.
std::vector<NamedFile> ModePictures(const Scenario& s, const model::Spacecraft& sc, const model::Modes& modes,
                                    std::vector<std::string>& warnings) {
  std::vector<Vec> shapes;
  std::vector<double> frequencies;
  for (Eigen::Index k = 0; k < modes.shapes.cols(); ++k) {
    shapes.push_back(sc.T() * modes.shapes.col(k));
    frequencies.push_back(modes.frequencies_hz[k]);
  }
  return MakeModePictures(*s.pictures, sc, shapes, frequencies, &warnings);
}

}  // namespace

ModalJobResult RunModalJob(const Scenario& s) {
  const jobs::BuildStage stage("the modal analysis (mesh, matrices, modes: up to " + std::to_string(model::EstimatedDofs(s.model)) +
                         " degrees of freedom)");
  const bool lab = s.environment.type == EnvironmentType::kLaboratory;
  model::BuildOptions bo;
  bo.with_suspension = lab;
  bo.gravity = s.environment.gravity;
  const model::Spacecraft sc = model::Spacecraft::Build(s.model, bo);
  const PaperReference* ref = s.reference ? &*s.reference : nullptr;

  ModalJobResult out;
  io::Json& j = out.summary;
  ModelJson(s, sc, j);
  std::ostringstream rep;
  rep << "scole-sim: " << s.model.name << ", " << ToString(s.environment.type) << " (" << s.model.units.name << "), "
      << sc.num_hybrid() << " DOFs\n";
  if (ref) rep << "paper: " << ref->source << "\n";
  MassProperties(s, sc, ref, rep, j);
  const SpMat K = lab ? Statics(s, sc, ref, rep, j) : sc.K_elastic();
  const model::Modes modes = model::ComputeModes(sc, K, s.modes.count);  // whole clusters
  jobs::NoteRaisedCount(out.notes, "modes.count", s.modes.count, static_cast<int>(modes.shapes.cols()));
  const std::vector<double>* paper_f = ref ? (lab ? &ref->frequencies_laboratory : &ref->frequencies_space) : nullptr;
  if (paper_f && paper_f->empty()) paper_f = nullptr;
  out.tables.push_back(ModesTable(sc, modes, paper_f, lab, rep));
  ModesJson(sc, modes, ref, paper_f, j);
  out.tables.push_back(ModeShapesTable(s, sc, modes));
  out.tables.push_back(EffectiveMass(s, sc, modes, j));
  if (!out.notes.empty()) j["notes"] = out.notes;
  if (s.pictures) out.files = ModePictures(s, sc, modes, out.warnings);
  if (!out.warnings.empty()) j["warnings"] = out.warnings;
  out.report = rep.str();
  return out;
}

}  // namespace scole::sim
