#pragma once
/// @file pictures.hpp
/// The pictures of a simulation run (issue 6): time-lapse deformation images (the paper's
/// Figs. 5 and 8a), 3-D frames, plots of the histories (Figs. 4, 6, 7, 8b, eigenvalue tracks)
/// and a ParaView series; and the pictures of the modal job's mode shapes (Table 4). Built from plain run data: the dynamics never sees the renderer and
/// the renderer never sees the dynamics; this file is where the two meet.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scole/core/name_value.hpp"
#include "scole/core/types.hpp"
#include "scole/model/spacecraft.hpp"

namespace scole::sim {

/// The structure's motion under one actuation scheme, sampled at the run's output times.
struct SchemeMotion {
  std::string scheme;            ///< "shuttle", "distributed", "ten_actuators" or the user's name
  std::vector<double> times;     ///< [s], increasing
  /// Rigid reference attitude at each time: body frame -> the frame the pictures are drawn in
  /// (the pre-maneuver body frame), the zero-order rotation theta(t) about the maneuver axis.
  std::vector<Mat3> attitude;
  /// Rigid reference position of the body frame's origin O at each time (pre-maneuver body
  /// frame) [length]; zero for rotations about O.
  std::vector<Vec3> origin;
  /// Elastic displacements relative to the rigid reference at each time: size
  /// spacecraft.num_full() (6 per mesh node: 3 translations, 3 rotations, body axes; then the
  /// body's 6), the first-order perturbation x mapped by Spacecraft::T() [length, rad].
  std::vector<Vec> displacement;
};

/// Histories to plot (one entry per output time unless said otherwise).
struct PlotData {
  std::string length_unit, force_unit;  ///< the model's unit names (e.g. "ft", "lb")
  // The maneuver (Fig. 4): theta [rad], rate [rad/s], acceleration [rad/s^2], moment [force length].
  std::vector<double> time, theta, rate, accel, moment;
  struct Scheme {
    std::string scheme;
    std::vector<double> energy;  ///< vibration energy (Fig. 6) [force length]
    /// Modal forces summed over the flexible modes (Fig. 8b): the sum over modes of the
    /// tangential, centrifugal and control (actuator) generalised forces [force length^0.5 ...
    /// in mass-normalised modal units]. May be empty.
    std::vector<double> tangential, centrifugal, control;
  };
  std::vector<Scheme> schemes;
  /// Force distribution over the structure (Fig. 7): the distributed actuation's nodal force
  /// per unit angular acceleration, body frame, one per mesh node [force / (rad/s^2)]. May be empty.
  std::vector<Vec3> force_distribution;
  /// Frozen eigenvalues (Tables 5-6): rows = eigen_times, columns = modes. May be empty.
  std::vector<double> eigen_times;
  Mat eigen_real_parts, eigen_frequencies_hz;
  /// Sensor and pointing histories (output.sensors, output.pointing): one figure each, a panel
  /// per quantity, a curve per scheme (named). May be empty.
  struct ProbePanel {
    std::string title, y_label;
    std::vector<std::pair<std::string, std::vector<double>>> series;  ///< (scheme, one value per time)
  };
  struct ProbeFigure {
    std::string file, title;  ///< the PNG's name (plot-*.png) and its title
    std::vector<ProbePanel> panels;
  };
  std::vector<ProbeFigure> probe_figures;
};

/// What to draw (the `output:` section of a scenario, docs/config.md).
struct PicturesConfig {
  /// Limits checked by the scenario reader (with file:line) and again by MakePictures: image
  /// sides [px], instants per list, and the width of a time-lapse composite [px].
  static constexpr int kMinSize = 16, kMaxSize = 4096, kMaxInstants = 100, kMaxCompositeWidth = 16384;
  bool plots = true;  ///< PNG plots of every history present in PlotData
  struct Timelapse {
    std::vector<double> times;          ///< instants [s]; empty: no time-lapse
    double amplification = 10;          ///< FACT, printed on the image
    Vec3 view = Vec3::UnitX();          ///< view direction (the paper's: along x0, from behind)
    Vec3 up = -Vec3::UnitZ();           ///< image's up direction (body frame)
    int width = 480, height = 640;      ///< one instant [px]
    /// The keys (output.timelapse).
    template <typename Archive>
    void Serialize(Archive& a) {
      a.Visit(Key("times", &times, {.form = Form::kNonNegative}));
      // Without times there is no time-lapse: its other keys would have no effect.
      const bool drawn = !times.empty();
      const Misplaced no_times{true, "without times there is no time-lapse to draw", "add times, or remove the key"};
      a.Visit(Key("amplification", &amplification, {.form = Form::kNonNegative}), drawn, no_times);
      a.Visit(Key("view", &view, {.form = Form::kViewDirection}), drawn, no_times);
      a.Visit(Key("up", &up, {.form = Form::kViewDirection}), drawn, no_times);
      a.Visit(SCOLE_NVP(width), drawn, no_times);
      a.Visit(SCOLE_NVP(height), drawn, no_times);
    }
    /// Throws InputError (relative key): too many instants, sizes, up parallel to view,
    /// a composite wider than kMaxCompositeWidth.
    void Validate() const;
  } timelapse;
  struct Frames {
    std::vector<double> times;          ///< 3-D perspective frames at these instants; empty: none
    double amplification = 10;
    int width = 1024, height = 768;
    /// The keys (output.frames); without `motion` (the modal job, where only the size is used,
    /// by output.modes.frames) `times` and `amplification` are errors.
    template <typename Archive>
    void Serialize(Archive& a, bool motion = true) {
      const Misplaced modal{true, "the modal analysis uses only the frames' width and height (output.modes.frames)",
                            "remove the key, or add a simulation section"};
      a.Visit(Key("times", &times, {.form = Form::kNonNegative}), motion, modal);
      const bool drawn = !times.empty();
      const Misplaced no_times{true, "without times there are no frames to draw", "add times, or remove the key"};
      a.Visit(Key("amplification", &amplification, {.form = Form::kNonNegative}), motion && drawn,
              motion ? no_times : modal);
      a.Visit(SCOLE_NVP(width), drawn || !motion, no_times);
      a.Visit(SCOLE_NVP(height), drawn || !motion, no_times);
    }
    /// Throws InputError (relative key): too many instants, sizes.
    void Validate() const;
  } frames;
  bool paraview = false;                ///< DIR/motion-<scheme>.pvd + .vtp files
  bool hdf5 = false;                    ///< DIR/results.h5 too, as --hdf5 (not a picture; needs an HDF5 build)
  double paraview_step = 0.1;           ///< [s] between the series' steps (0: every output time)
  /// The mode-shape pictures of the modal job (MakeModePictures); an error in a simulation run.
  struct Modes {
    /// Most modes drawn; composite grid columns.
    static constexpr int kMaxCount = 100, kColumns = 4;
    int count = 12;                     ///< the first `count` flexible modes; 0: none
    /// Largest nodal translation of each drawn shape, as a fraction of the structure's size
    /// (the diagonal of its undeformed bounding box): mode shapes have arbitrary scale.
    double amplification = 0.15;
    Vec3 view = Vec3::UnitX();          ///< as Timelapse::view
    Vec3 up = -Vec3::UnitZ();           ///< as Timelapse::up
    int width = 480, height = 640;      ///< one mode [px]
    bool frames = false;                ///< also a perspective mode-<k>-3d.png (Frames' size)
    /// The keys (output.modes).
    template <typename Archive>
    void Serialize(Archive& a) {
      a.Visit(SCOLE_NVP(count));
      const bool drawn = count > 0;
      const Misplaced none{true, "with count 0 no mode is drawn", "a count above 0, or remove the key"};
      a.Visit(Key("amplification", &amplification, {.form = Form::kPositive}), drawn, none);
      a.Visit(Key("view", &view, {.form = Form::kViewDirection}), drawn, none);
      a.Visit(Key("up", &up, {.form = Form::kViewDirection}), drawn, none);
      a.Visit(SCOLE_NVP(width), drawn, none);
      a.Visit(SCOLE_NVP(height), drawn, none);
      a.Visit(SCOLE_NVP(frames), drawn, none);
    }
    /// Throws InputError (relative key): count, amplification above 1, sizes, up parallel
    /// to view, a composite taller than kMaxCompositeWidth.
    void Validate() const;
  } modes;

  /// The frames' keys as the run uses them (Frames::Serialize's `motion`).
  struct FramesKeys {
    Frames& frames;
    bool motion;
    template <typename Archive>
    void Serialize(Archive& a) {
      frames.Serialize(a, motion);
    }
    void Validate() const { frames.Validate(); }
  };
  /// What the scenario's run can draw (by default everything): a simulation run draws plots,
  /// and the deformed structure (time-lapses, frames, ParaView) only with the free-space
  /// first-order or quasi-modal equations; the modal job draws the mode shapes (with the
  /// frames' size).
  struct Use {
    bool plots = true;        ///< a simulation run
    bool motion = true;       ///< a simulation run that records the deformed structure
    bool mode_shapes = true;  ///< the modal job
  };
  /// The keys of the `output` section; a key the run cannot use is an error when given
  /// (docs/config.md, "Which keys each run uses"). Without `use`: everything (an overload, not
  /// a default argument `Use use = {}`: clang rejects a nested class's default member
  /// initializers in a default argument inside the enclosing class).
  template <typename Archive>
  void Serialize(Archive& a) {
    Serialize(a, Use{});
  }
  /// The same for a run that can draw what `use` says.
  template <typename Archive>
  void Serialize(Archive& a, Use use) {
    const Misplaced cannot_draw =
        use.plots ? Misplaced{true,
                              "time-lapses, frames and ParaView series draw the first-order deformation of a "
                              "free-space run",
                              "environment.type: space with simulation.equations: first_order or quasi_modal, or "
                              "plots only"}
                  : Misplaced{true, "the modal analysis draws the mode shapes only",
                              "remove the key, or add a simulation section"};
    a.Visit(SCOLE_NVP(plots), use.plots, cannot_draw);
    a.Visit(SCOLE_NVP(paraview), use.motion, cannot_draw);
    a.Visit(Key("paraview_step", &paraview_step, {.form = Form::kNonNegative}), use.motion && paraview,
            use.motion ? Misplaced{true, "the step of a ParaView series, which is not asked for",
                                   "remove the key, or paraview: true"}
                       : cannot_draw);
    a.Visit(SCOLE_NVP(hdf5));
    a.Visit(SCOLE_NVP(timelapse), use.motion, cannot_draw);
    FramesKeys frames_keys{frames, use.motion};
    a.Visit(Key("frames", &frames_keys), use.motion || use.mode_shapes, cannot_draw);
    a.Visit(SCOLE_NVP(modes), use.mode_shapes,
            Misplaced{true, "the mode-shape pictures of the modal analysis (a scenario without a simulation section)",
                      "remove the key"});
  }
  /// Throws InputError (relative key) for hdf5: true in a build without HDF5.
  void Validate() const;
};

/// A file of the run's results: name in the output directory, content (text or PNG bytes).
using NamedFile = std::pair<std::string, std::string>;

/// Every picture the config asks for, as files: timelapse-<scheme>.png (composite) and
/// timelapse-<scheme>-t<time>.png, frame-<scheme>-<k>.png, plot-*.png, motion-<scheme>.pvd
/// and its .vtp files. Throws InputError for bad options (a time outside the run, a bad size).
/// With `warnings`, a picture that cannot be made (InputError or NumericalError from the
/// renderer, PLplot or the checks of one figure) is left out and described there, one line per
/// picture stage, and the others are still made (a run keeps its results: docs/results.md,
/// "warnings"); the options and the motions' sizes are still checked first and throw.
std::vector<NamedFile> MakePictures(const PicturesConfig& config, const model::Spacecraft& spacecraft,
                                    const std::vector<SchemeMotion>& motions, const PlotData& data,
                                    std::vector<std::string>* warnings = nullptr);

/// Modes whose |frequency| is below this are rigid-body modes [Hz] (numerically below 1e-7 Hz
/// for free-free SCOLE and the laboratory's yaw about the cable; the laboratory's slowest
/// rocking mode, 0.027 Hz, is well above and is drawn).
inline constexpr double kRigidModeHz = 1e-3;

/// The size the pictures measure deformation against: the diagonal of the undeformed bounding
/// box of the mesh nodes and the drawn reference body (its visual meshes or equivalent box)
/// [length].
double DrawingSpan(const model::Spacecraft& spacecraft);

/// `shape` (size num_full, 6 per mesh node then the body's 6) scaled so that its largest nodal
/// translation (the norm of a mesh node's 3 translations) is `size` [length]; the body's DOFs
/// and the rotations scale with it. A shape without translation is returned unchanged.
Vec ScaleModeShape(const model::Spacecraft& spacecraft, const Vec& shape, double size);

/// The mode-shape pictures (config.modes): for each of the first `count` flexible modes k
/// (1-based index into `shapes`, as in modes.csv; modes below kRigidModeHz are skipped),
/// mode-<k>.png: the undeformed structure dashed grey and the shape, scaled by ScaleModeShape
/// to amplification x DrawingSpan, solid, orthographic in two views side by side (along
/// modes.view, and along modes.up x modes.view: 2 x width wide), the mode number and
/// frequency printed; modes.png: all of them in a grid of up to Modes::kColumns per row (one
/// camera, one scale); with modes.frames, mode-<k>-3d.png drawn as a 3-D frame.
/// `shapes[k]`: mode k's full-DOF nodal displacement (Spacecraft::T() times the hybrid shape),
/// size num_full; `frequencies_hz[k]` its frequency [Hz]. Throws InputError for bad options or
/// inputs of the wrong size. With `warnings`, a drawing failure is described there instead of
/// thrown (as MakePictures).
std::vector<NamedFile> MakeModePictures(const PicturesConfig& config, const model::Spacecraft& spacecraft,
                                        const std::vector<Vec>& shapes, const std::vector<double>& frequencies_hz,
                                        std::vector<std::string>* warnings = nullptr);

}  // namespace scole::sim
