if(SHOPCHIMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer, for the tests that plan on several threads (docs/library.md): a build
# directory of its own, since it cannot be combined with AddressSanitizer.
if(SHOPCHIMP_TSAN)
  if(SHOPCHIMP_SANITIZE)
    message(FATAL_ERROR "SHOPCHIMP_TSAN and SHOPCHIMP_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -g -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
