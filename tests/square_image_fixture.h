// Device tests that draw a scene into a square image under one shading model
// (the fast-phong tests compare models pixel by pixel this way).
#pragma once

#include "device_fixture.h"

namespace vkphong::test {

class SquareImageTest : public DeviceTest {
 protected:
  Image draw(const Scene& scene, int size, ShadingModel model) {
    RenderSettings s;
    s.width = s.height = size;
    s.shading = model;
    return render(scene, s).image;
  }
};

}  // namespace vkphong::test
