shopchimp_library(sc_lisp
  value.cpp printer.cpp hash_table.cpp numbers.cpp
  interpreter.cpp compiler.cpp nodes.cpp compiler_forms.cpp compiler_bindings.cpp
  compiler_places.cpp compiler_loops.cpp compiler_quasiquote.cpp
  builtins_numbers.cpp builtins_lists.cpp builtins_sequences.cpp builtins_data.cpp format.cpp)
target_link_libraries(sc_lisp PUBLIC sc_support fmt::fmt)
