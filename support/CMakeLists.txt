shopchimp_library(sc_support source.cpp diagnostic.cpp limits.cpp output_file.cpp stack.cpp)
target_link_libraries(sc_support PUBLIC fmt::fmt)
