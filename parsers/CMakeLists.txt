shopchimp_library(sc_parsers
  lisp_number.cpp
  lisp_reader.cpp
  chimp/chimp_grammar.cpp
  hddl/sexpr.cpp
  hddl/reader.cpp
)
target_link_libraries(sc_parsers PUBLIC sc_support sc_lisp Boost::headers fmt::fmt)
