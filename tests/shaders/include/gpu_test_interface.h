// Push constants of the GPU core's test shaders (gpu_test_*.comp), shared between GLSL and C++.
#ifndef VKBTF_GPU_TEST_INTERFACE_H
#define VKBTF_GPU_TEST_INTERFACE_H
#include "interface_common.h"
VKBTF_INTERFACE_BEGIN
struct GpuTestTexelPush {
  uint count;
  float scale;
};
VKBTF_ASSERT_SIZE(GpuTestTexelPush, 8);
struct GpuTestGridPush {
  uint count;
};
VKBTF_ASSERT_SIZE(GpuTestGridPush, 4);
struct GpuTestSamplePush {
  uint width;
  uint height;
  float layer;
  float lod;
};
VKBTF_ASSERT_SIZE(GpuTestSamplePush, 16);
struct GpuTestTrianglePush {
  vec4 color;
  float depth;
  float pad0;
  float pad1;
  float pad2;
};
VKBTF_ASSERT_SIZE(GpuTestTrianglePush, 32);
VKBTF_INTERFACE_END
#endif
