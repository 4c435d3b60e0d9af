// SPDX-License-Identifier: Apache-2.0
// The scenes of polardot-render and polardot-shade: an orthographic camera
// along -z onto a sphere, a tilted plane or a tilted torus.
#pragma once

#include <vector>

namespace polardot::render {

enum class Scene { sphere, plane, torus };

// What the camera sees through each pixel (row-major, size x size): whether
// it hits the surface, the normal's polar angles by eq. (4) in radians, and
// the texture coordinates u, v in [0, 1).  The G-buffer of polardot-shade.
struct GeometrySample {
    bool hit = false;
    double alpha = 0, beta = 0;
    double u = 0, v = 0;
};
std::vector<GeometrySample> scene_geometry(Scene scene, int size);

}  // namespace polardot::render
