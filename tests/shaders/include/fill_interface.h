// Push constants of fill.comp, shared between GLSL and C++.
#ifndef VKBTF_FILL_INTERFACE_H
#define VKBTF_FILL_INTERFACE_H
#include "interface_common.h"
VKBTF_INTERFACE_BEGIN
struct FillPush {
  uint count;
  float value;
};
VKBTF_ASSERT_SIZE(FillPush, 8);
VKBTF_INTERFACE_END
#endif
