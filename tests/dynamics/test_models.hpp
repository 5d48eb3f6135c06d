#pragma once
// Small structures for dynamics tests, built in code (no files).
#include "scole/model/model_spec.hpp"

namespace scole::testing {

/// A rigid body with principal inertia `I` at O, no appendage.
inline model::ModelSpec RigidBody(const Vec3& I, double mass = 10.0) {
  model::ModelSpec m;
  m.name = "rigid";
  m.units = *FindUnitSystem("SI");
  model::RigidBodySpec b;
  b.name = "body";
  b.mass = mass;
  b.inertia = I.asDiagonal();
  m.bodies.push_back(b);
  m.reference_body = "body";
  return m;
}

/// A body (I = diag(4, 6, 8)) with two flexible arms: one along x (4 elements), one bent
/// (along -y, then z), so that no symmetry hides an error.
inline model::ModelSpec FlexibleArms(int elements = 4) {
  model::ModelSpec m = RigidBody(Vec3(4.0, 6.0, 8.0), 20.0);
  m.name = "arms";
  m.points = {{"A1", Vec3(0.5, 0.1, 0.0)}, {"T1", Vec3(3.0, 0.1, 0.2)},
              {"A2", Vec3(-0.2, -0.5, 0.1)}, {"K2", Vec3(-0.2, -2.5, 0.1)}, {"T2", Vec3(-0.2, -2.5, 1.6)}};
  fe::BeamSection s;
  s.EA = 3e3;  // axial only ~10x stiffer than bending: keeps the test ODE non-stiff
  s.EI_y = 80;
  s.EI_z = 120;
  s.GJ = 60;
  s.mass_per_length = 0.4;
  s.polar_gyration_sq = 1e-3;
  m.sections.push_back({"arm", s});
  auto add = [&](const char* name, const char* a, const char* b) {
    model::MemberSpec mm;
    mm.name = mm.group = name;
    mm.from = a;
    mm.to = b;
    mm.section = "arm";
    mm.elements = elements;
    m.members.push_back(mm);
  };
  add("arm1", "A1", "T1");
  add("arm2a", "A2", "K2");
  add("arm2b", "K2", "T2");
  m.bodies[0].attached = {"A1", "A2"};
  m.lumped_masses.push_back({"tip", "T2", 0.3, "", {}});
  return m;
}

}  // namespace scole::testing

namespace scole::testing {

/// A uniform cantilever of length L along x0 from the hub centre O (rotation about z0 is
/// in-plane bending), `elements` Hermite elements.
inline model::ModelSpec HubCantilever(int elements = 8, double L = 2.0) {
  model::ModelSpec m = RigidBody(Vec3(100.0, 100.0, 100.0), 100.0);
  m.name = "hub";
  m.points = {{"root", Vec3(0, 0, 0)}, {"tip", Vec3(L, 0, 0)}};
  fe::BeamSection s;
  s.EA = 1e6;
  s.EI_y = s.EI_z = 50.0;
  s.GJ = 40.0;
  s.mass_per_length = 1.0;
  s.polar_gyration_sq = 1e-4;
  m.sections.push_back({"beam", s});
  model::MemberSpec mm;
  mm.name = mm.group = "beam";
  mm.from = "root";
  mm.to = "tip";
  mm.section = "beam";
  mm.elements = elements;
  mm.reference = Vec3(0, 1, 0);
  m.members.push_back(mm);
  m.bodies[0].attached = {"root"};
  return m;
}

}  // namespace scole::testing
