#pragma once
// The fixed scene of the render tests: a hexapod-like set of boxes standing on a grid, seen
// from front-right above. Changing it changes the golden images (see test_render.cpp).
#include "render/scene.h"

namespace gs::render::test {

struct TestScene {
    Scene scene;
    Rgba legColours[6];
    Eigen::Vector3d femurMid[6];  ///< centre of each leg's femur link
    Eigen::Vector3d centreOfMass; ///< on the floor, drawn as an on-top marker
};

TestScene makeTestScene();

} // namespace gs::render::test
