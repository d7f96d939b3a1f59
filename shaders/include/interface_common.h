// Makes one header per shader interface valid GLSL and C++: types, struct keyword, size asserts.
#ifndef VKBTF_INTERFACE_COMMON_H
#define VKBTF_INTERFACE_COMMON_H
#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace vkbtf::gpu_interface {
using uint = std::uint32_t;
using glm::vec2; using glm::vec4; using glm::ivec2; using glm::ivec4; using glm::uvec2; using glm::uvec4;
}
#define VKBTF_INTERFACE_BEGIN namespace vkbtf::gpu_interface {
#define VKBTF_INTERFACE_END }
#define struct struct
#define VKBTF_ASSERT_SIZE(T, n) static_assert(sizeof(T) == (n), #T " size differs from its GLSL layout")
#else
#define VKBTF_INTERFACE_BEGIN
#define VKBTF_INTERFACE_END
#define struct struct
#define VKBTF_ASSERT_SIZE(T, n)
#endif
#endif
