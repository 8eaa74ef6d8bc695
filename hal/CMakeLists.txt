# twip_hal: abstract interfaces and the data types they pass (types/), no code; a leaf shared by
# firmware/, every platform and sim_host/ that includes none of them (tests/layering).
add_library(twip_hal INTERFACE)
target_include_directories(twip_hal INTERFACE ${PROJECT_SOURCE_DIR})
