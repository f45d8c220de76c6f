// Deformable sheaves: the loads the flank points put on each face this step move its deflection
// field on by one step (pulleys/sheave_deflection.hpp); the contacts of the next step see it.
#include <algorithm>

#include "sim/engine/stages.hpp"

namespace pushbelt {

void stage_sheave_loads(const Model& m, Data& d) {
  const int nb = m.block.count;
  const std::size_t np = m.block.flank_points.size();
  // One face per iteration: each gathers its loads in point order, so any thread count gives the
  // same sums.
#pragma omp for schedule(static) nowait
  for (int face = 0; face < 4; ++face) {
    const PulleyModel& pm = m.pulley[face / 2];
    if (!pm.deformable) continue;
    SheaveFaceState& st = d.sheave_face[face];
    std::fill(st.load.begin(), st.load.end(), 0.0);
    // Only the blocks at this face's pulley can load it; their points in point order.
    for (int b = 0; b < nb; ++b) {
      if (d.block_pulley[b] != face / 2) continue;
      for (const FlankLoad* l = &d.flank_load[std::size_t(b) * np]; l < &d.flank_load[std::size_t(b + 1) * np]; ++l) {
        if (l->face == face) add_point_load(st, l->radius, l->cos_t, l->sin_t, l->axial);
      }
    }
    const double before = st.stored;
    st.last_work = update_face(pm.face_deflection[face % 2], st, m.opt.dt);
    st.last_stored_change = st.stored - before;
  }
}

// What the loads did on the faces and the faces did not store, they dissipated.
void stage_sheave_books(const Model& m, Data& d) {
#pragma omp single nowait
  for (int face = 0; face < 4; ++face) {
    if (!m.pulley[face / 2].deformable) continue;
    d.energy.dissipated_sheave_deflection += d.sheave_face[face].last_work - d.sheave_face[face].last_stored_change;
  }
}

double sheave_stored_energy(const Model& m, const Data& d) {
  double e = 0;
  for (int face = 0; face < 4; ++face) {
    if (m.pulley[face / 2].deformable) e += d.sheave_face[face].stored;
  }
  return e;
}

}  // namespace pushbelt
