#pragma once
// One step of a contact history (the tangential xi, the rolling psi): the
// displacement advanced by its rate, then projected on the tangent plane of
// the current normal, as LAMMPS gran/hooke/history does for xi:
//
//   h <- h + v dt,   h <- h - (h.n) n
//
// n the unit normal (from i to j); old the history (nullptr: a new contact,
// h starts at 0). trial2 = |h + v dt|^2 before the projection, kept for the
// sliders' energy bookkeeping. Written component by component and without
// branches, so that the contact law stays one vectorisable expression.

namespace granref::contact {

struct HistoryStep {
  double x, y, z;  // the projected history
  double trial2;   // |old + v dt|^2
};

inline HistoryStep advance_projected(const double* old, double vx, double vy, double vz, double dt, const double n[3]) {
  double x = (old ? old[0] : 0.0) + vx * dt;
  double y = (old ? old[1] : 0.0) + vy * dt;
  double z = (old ? old[2] : 0.0) + vz * dt;
  const double trial2 = x * x + y * y + z * z;
  const double xn = x * n[0] + y * n[1] + z * n[2];
  x -= xn * n[0]; y -= xn * n[1]; z -= xn * n[2];
  return {x, y, z, trial2};
}

}  // namespace granref::contact
