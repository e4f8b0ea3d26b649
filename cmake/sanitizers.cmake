# The sanitizer build (make test-asan, README "Sanitizers and leaks"):
# -DLUCENT_SANITIZE=address,undefined,float-cast-overflow adds
# -fsanitize=<list> to every compile and link of the project, keeps frame
# pointers for readable stacks, makes every finding fatal
# (-fno-sanitize-recover=all: g++'s "undefined" group leaves out
# float-cast-overflow, so =undefined alone would not cover it), and lowers
# the optimisation to LUCENT_SANITIZE_OPT (given after the build type's flags,
# so it wins over Release's -O3).
# Empty (the default): nothing changes.
set(LUCENT_SANITIZE "" CACHE STRING
    "Sanitizers for -fsanitize= (e.g. address,undefined,float-cast-overflow); empty for none")
set(LUCENT_SANITIZE_OPT "-O1 -g1" CACHE STRING
    "Optimisation and debug flags of the sanitizer build")

if(LUCENT_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LUCENT_SANITIZE needs g++ or clang++, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(lucent_san_flags -fsanitize=${LUCENT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  separate_arguments(lucent_san_opt UNIX_COMMAND "${LUCENT_SANITIZE_OPT}")
  add_compile_options(${lucent_san_flags} ${lucent_san_opt})
  add_link_options(-fsanitize=${LUCENT_SANITIZE})
  message(STATUS "Sanitizers: -fsanitize=${LUCENT_SANITIZE} ${LUCENT_SANITIZE_OPT}")
endif()
