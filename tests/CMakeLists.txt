# Unit, physics-validation and image-regression tests, mirroring the source folders.
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(cases)
add_subdirectory(render)
add_subdirectory(mesh)
add_subdirectory(kernels)
add_subdirectory(contact)
add_subdirectory(validation)
