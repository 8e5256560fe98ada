#pragma once
// The particles seen as voxel templates (Particle::shape >= 0), grouped into the images of their bodies: the
// spheres with the same body and the same pose origin (equal bit for bit within an image) are one posed template.
// Both couplings cover a template's cells image by image and give each cell to the nearest sphere of its image
// (equal distance: the first in the order, i.e. the smaller id), whose rigid velocity and torque arm stand for the
// body's at that cell.
#include <array>
#include <cstddef>
#include <vector>

#include "lbm/coupling/particle_coupling.h"

namespace lbm {

struct TemplateImages {
  std::vector<int> order;           // particle indices grouped by body and image, by id within an image
  std::vector<std::size_t> starts;  // image m is order[starts[m] .. starts[m + 1])
  std::size_t count() const { return starts.empty() ? 0 : starts.size() - 1; }
};

// Throws lbm::Error (naming `method`) when a particle's shape is not among the `shapes` templates set.
TemplateImages template_images(const std::vector<Particle>& particles, std::size_t shapes, const char* method);

// The sphere of image m nearest to the point c [cells]: an index into particles.
int nearest_sphere(const std::vector<Particle>& particles, const TemplateImages& images, std::size_t m,
                   const std::array<double, 3>& c);

}  // namespace lbm
