# The SHOP domain records the loader delivers, and what reading them needs beyond the Lisp
# values (the engine and the translator both read PDDL effects through it).
shopchimp_library(sc_shop_model pddl_effect.cpp)
target_link_libraries(sc_shop_model PUBLIC sc_lisp_values)
