shopchimp_library(sc_lisp value.cpp printer.cpp hash_table.cpp)
target_link_libraries(sc_lisp PUBLIC sc_support fmt::fmt)
