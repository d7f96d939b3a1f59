# engine/btf/generator: procedural materials, the CPU reference and the GPU backend of `vkbtf generate`.
target_sources(vkbtf_btf PRIVATE
  generator.cpp
  gpu_generator.cpp
  layout.cpp
  materials_cloth.cpp
  materials_stone.cpp
  materials_test.cpp
  noise.cpp
  realism.cpp)
