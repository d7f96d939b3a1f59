# engine/btf: directions and samplings, the dataset interface, readers/writers, the generator.
vkbtf_add_stage(btf)
target_link_libraries(vkbtf_btf PUBLIC vkbtf_gpu vkbtf_io PRIVATE vkbtf_shaders Eigen3::Eigen)
target_sources(vkbtf_btf PRIVATE
  contact_sheet.cpp
  dataset.cpp
  dfmf.cpp
  dfmf_writer.cpp
  directions.cpp
  image_folder.cpp
  open_btf.cpp)
add_subdirectory(generator)
