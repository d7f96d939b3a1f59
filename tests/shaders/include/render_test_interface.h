// Push constants of the renderer's test compute shader (render_test_hash.comp), GLSL and C++.
#ifndef VKBTF_RENDER_TEST_INTERFACE_H
#define VKBTF_RENDER_TEST_INTERFACE_H
#include "interface_common.h"
VKBTF_INTERFACE_BEGIN
struct RenderTestHashPush {
  uint count;
  uint seed32;
};
VKBTF_ASSERT_SIZE(RenderTestHashPush, 8);
VKBTF_INTERFACE_END
#endif
