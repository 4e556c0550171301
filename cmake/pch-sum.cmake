# cmake -DPCH=<precompiled header> -DDEPFILE=<its depfile> -DWORKDIR=<folder it was compiled in>
#       -DFLAGS=<its flags.make> -DROOTS=<build folder>;<source folder> -P pch-sum.cmake
# Writes PCH.sum, which ccache hashes instead of the precompiled header (pch_external_checksum, CMakeLists.txt):
# GCC's and Clang's headers record the absolute paths of the headers in them, so that a clone at another path
# produced another file from the same sources and missed the cache on every test object. The sum covers what the
# header is made of: each input named in its depfile (as the depfile names it: relative to the build's folder, or a
# system path) with the SHA-256 of its contents, and the flags it was compiled with, the clone's folders replaced
# by placeholders. The compiler is in each test object's own hash. Written only when it changes.
file(READ "${DEPFILE}" deps)
string(REGEX REPLACE "\\\\\r?\n" " " deps "${deps}")
string(REGEX REPLACE "^[^:]*:" "" deps "${deps}")
separate_arguments(deps UNIX_COMMAND "${deps}")
set(sum "")
foreach(dep IN LISTS deps)
  get_filename_component(path "${dep}" ABSOLUTE BASE_DIR "${WORKDIR}")
  if(EXISTS "${path}" AND NOT IS_DIRECTORY "${path}")
    file(SHA256 "${path}" hash)
    string(APPEND sum "${dep} ${hash}\n")
  else()
    string(APPEND sum "${dep} missing\n")
  endif()
endforeach()
file(READ "${FLAGS}" flags)
set(index 0)
foreach(root IN LISTS ROOTS)
  string(REPLACE "${root}" "<root${index}>" flags "${flags}")
  math(EXPR index "${index} + 1")
endforeach()
string(SHA256 digest "${sum}${flags}")
set(old "")
if(EXISTS "${PCH}.sum")
  file(READ "${PCH}.sum" old)
endif()
if(NOT old STREQUAL "${digest}\n")
  file(WRITE "${PCH}.sum" "${digest}\n")
endif()
