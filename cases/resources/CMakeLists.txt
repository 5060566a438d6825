# rw_resources: memory and disk estimate of a case from its mesh counts and output
# settings, checked against the [limits] keys before a run starts.
add_library(rw_resources case_resources.cpp resource_estimate.cpp)
target_include_directories(rw_resources PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_resources PUBLIC rw_cases PRIVATE railweld_flags)
