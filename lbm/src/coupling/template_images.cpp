// Template particles grouped by image (see template_images.h).
#include "coupling/template_images.h"

#include <algorithm>
#include <string>

#include "lbm/core/error.h"

namespace lbm {

TemplateImages template_images(const std::vector<Particle>& particles, std::size_t shapes, const char* method) {
  TemplateImages im;
  for (std::size_t n = 0; n < particles.size(); ++n) {
    const Particle& p = particles[n];
    if (p.body < 0 || p.shape < 0 || !(p.radius > 0)) continue;
    if (p.shape >= static_cast<int>(shapes))
      throw Error(std::string(method) + ": particle " + std::to_string(p.id) + " has voxel template " +
                  std::to_string(p.shape) + ", but " + std::to_string(shapes) + " are set");
    im.order.push_back(static_cast<int>(n));
  }
  std::sort(im.order.begin(), im.order.end(), [&particles](int a, int b) {
    const Particle &p = particles[a], &q = particles[b];
    if (p.body != q.body) return p.body < q.body;
    if (p.pose.x != q.pose.x) return p.pose.x < q.pose.x;
    if (p.id != q.id) return p.id < q.id;
    return a < b;
  });
  for (std::size_t k = 0; k < im.order.size(); ++k) {
    const Particle &p = particles[im.order[k]];
    if (k == 0 || p.body != particles[im.order[k - 1]].body || p.pose.x != particles[im.order[k - 1]].pose.x)
      im.starts.push_back(k);
  }
  if (!im.order.empty()) im.starts.push_back(im.order.size());
  return im;
}

int nearest_sphere(const std::vector<Particle>& particles, const TemplateImages& images, std::size_t m,
                   const std::array<double, 3>& c) {
  int nearest = images.order[images.starts[m]];
  double best = 0;
  for (std::size_t k = images.starts[m]; k < images.starts[m + 1]; ++k) {
    const std::array<double, 3>& x = particles[images.order[k]].x;
    const double d2 = (c[0] - x[0]) * (c[0] - x[0]) + (c[1] - x[1]) * (c[1] - x[1]) + (c[2] - x[2]) * (c[2] - x[2]);
    if (k == images.starts[m] || d2 < best) {
      nearest = images.order[k];
      best = d2;
    }
  }
  return nearest;
}

}  // namespace lbm
