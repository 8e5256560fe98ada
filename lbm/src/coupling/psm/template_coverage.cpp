// Rigid bodies seen as posed voxel templates (Particle::shape >= 0, lbm/geometry/template_shape.h): each image of a
// body (its spheres with the same body and pose) covers the cells of this rank that its template reaches, with the
// template's fraction (sampled, or closed-form with subcells 0); each cell is entered on the nearest of that image's
// spheres (coupling/template_images.h), whose v + omega x (c - x) is the rigid velocity at the cell and whose
// centre is the torque arm's origin, so the caller's sums over the spheres give the body's force and torque (as for
// unions, lbm/src/coupling/psm/body_coverage.cpp).
#include <vector>

#include "coupling/template_images.h"
#include "geometry/sphere_cells.h"
#include "lbm/coupling/psm/psm_coupling.h"

namespace lbm {

void PsmCoupling::set_templates(std::vector<TemplateShape> shapes) {
  if (options_.subcells == 0)  // the closed form reads each template's signed distance field
    for (TemplateShape& t : shapes)
      if (!t.has_distance_field()) t.build_distance_field();
  shapes_ = std::move(shapes);
}

template <class Fraction>
void PsmCoupling::cover_image(const LocalGrid& grid, const TemplateShape& shape, const ShapePose& pose,
                              const TemplateImages& images, std::size_t m, Fraction fraction) {
  // The cells within reach (plus a cell) of the template frame's origin, clipped to this rank's interior.
  const CellBox box = sphere_cell_box(grid, pose.x, shape.reach() + 1);
  for (int gz = box.lo[2]; gz <= box.hi[2]; ++gz)
    for (int gy = box.lo[1]; gy <= box.hi[1]; ++gy)
      for (int gx = box.lo[0]; gx <= box.hi[0]; ++gx) {
        const std::array<double, 3> c{gx + 0.5, gy + 0.5, gz + 0.5};
        const double eps = fraction(c);
        if (!(eps > 0)) continue;
        add_coverage(grid, gx, gy, gz, nearest_sphere(particles_, images, m, c), eps);
      }
}

void PsmCoupling::map_templates(const LocalGrid& grid) {
  const TemplateImages images = template_images(particles_, shapes_.size(), "PSM");
  const int n = options_.subcells;
  for (std::size_t m = 0; m < images.count(); ++m) {
    const Particle& p0 = particles_[images.order[images.starts[m]]];
    const TemplateShape& shape = shapes_[p0.shape];
    const ShapePose& pose = p0.pose;
    // The fraction's rule is chosen once per image: sampled (n >= 1) or closed form (n = 0).
    if (n == 0)
      cover_image(grid, shape, pose, images, m,
                  [&](const std::array<double, 3>& c) { return shape.closed_form_fraction(c, pose); });
    else
      cover_image(grid, shape, pose, images, m,
                  [&](const std::array<double, 3>& c) { return shape.cell_fraction(c, pose, n); });
  }
}

}  // namespace lbm
