# The libraries the win64 master links that Debian ships no mingw-w64 build of: libxml2 and libzip,
# each built from Debian's own source package of the host's version (fetch_debian_source.sh), static,
# with only what the master uses (the description and .ssd parsers, the XSD validation of the
# checker, the text writer; zip reading and writing). zlib is Debian's libz-mingw-w64-dev.
# Included by flexarm_cross.cmake; gives flexarm_win64_libraries and the cache arguments that point
# the win64 sub-build at them (flexarm_win64_library_args).
set(win64_libraries ${flexarm_cross_dir}/win64/libraries)
set(win64_zlib /usr/x86_64-w64-mingw32/lib/libz.a)
set(win64_toolchain ${PROJECT_SOURCE_DIR}/cmake/toolchains/x86_64-w64-mingw32.cmake)
set(win64_common_args
  -DCMAKE_TOOLCHAIN_FILE:FILEPATH=${win64_toolchain} -DCMAKE_INSTALL_PREFIX:PATH=${win64_libraries}
  -DCMAKE_INSTALL_LIBDIR:STRING=lib -DCMAKE_BUILD_TYPE:STRING=Release
  "-DCMAKE_C_FLAGS_RELEASE:STRING=-O2 -DNDEBUG" -DBUILD_SHARED_LIBS:BOOL=OFF
  -DZLIB_INCLUDE_DIR:PATH=/usr/x86_64-w64-mingw32/include -DZLIB_LIBRARY:FILEPATH=${win64_zlib})

foreach(library libxml2 libzip)
  ExternalProject_Add(${library}_source
    PREFIX ${flexarm_cross_dir}/${library}-source
    SOURCE_DIR ${flexarm_cross_dir}/${library}-src
    DOWNLOAD_COMMAND ${PROJECT_SOURCE_DIR}/cmake/cross/fetch_debian_source.sh ${library}-dev ${library}
                     ${flexarm_cross_dir}/${library}-src
    CONFIGURE_COMMAND "" BUILD_COMMAND "" INSTALL_COMMAND "")
endforeach()

# Off: everything that reaches the network, other encodings (iconv) and compressors, and the
# modules the master does not call; on: the tree, push parser, XSD schemas (with their regexps and
# patterns), the writer, threads.
ExternalProject_Add(libxml2_win64
  PREFIX ${flexarm_cross_dir}/win64/libxml2
  SOURCE_DIR ${flexarm_cross_dir}/libxml2-src
  DOWNLOAD_COMMAND "" DEPENDS libxml2_source INSTALL_DIR ${win64_libraries}
  CMAKE_CACHE_ARGS ${win64_common_args}
    -DLIBXML2_WITH_ICONV:BOOL=OFF -DLIBXML2_WITH_LZMA:BOOL=OFF -DLIBXML2_WITH_ZLIB:BOOL=OFF
    -DLIBXML2_WITH_PYTHON:BOOL=OFF -DLIBXML2_WITH_PROGRAMS:BOOL=OFF -DLIBXML2_WITH_TESTS:BOOL=OFF
    -DLIBXML2_WITH_HTTP:BOOL=OFF -DLIBXML2_WITH_FTP:BOOL=OFF -DLIBXML2_WITH_MODULES:BOOL=OFF
    -DLIBXML2_WITH_CATALOG:BOOL=OFF -DLIBXML2_WITH_DOCB:BOOL=OFF -DLIBXML2_WITH_HTML:BOOL=OFF
    -DLIBXML2_WITH_C14N:BOOL=OFF -DLIBXML2_WITH_XINCLUDE:BOOL=OFF -DLIBXML2_WITH_XPTR:BOOL=OFF
    -DLIBXML2_WITH_SCHEMATRON:BOOL=OFF -DLIBXML2_WITH_LEGACY:BOOL=OFF -DLIBXML2_WITH_DEBUG:BOOL=OFF
    -DLIBXML2_WITH_THREADS:BOOL=ON -DLIBXML2_WITH_SCHEMAS:BOOL=ON
  BUILD_COMMAND ${flexarm_cross_make}
  BUILD_BYPRODUCTS ${win64_libraries}/lib/libxml2.a)

ExternalProject_Add(libzip_win64
  PREFIX ${flexarm_cross_dir}/win64/libzip
  SOURCE_DIR ${flexarm_cross_dir}/libzip-src
  DOWNLOAD_COMMAND "" DEPENDS libzip_source INSTALL_DIR ${win64_libraries}
  CMAKE_CACHE_ARGS ${win64_common_args}
    -DENABLE_COMMONCRYPTO:BOOL=OFF -DENABLE_GNUTLS:BOOL=OFF -DENABLE_MBEDTLS:BOOL=OFF
    -DENABLE_OPENSSL:BOOL=OFF -DENABLE_WINDOWS_CRYPTO:BOOL=OFF -DENABLE_BZIP2:BOOL=OFF
    -DENABLE_LZMA:BOOL=OFF -DENABLE_ZSTD:BOOL=OFF -DBUILD_TOOLS:BOOL=OFF -DBUILD_REGRESS:BOOL=OFF
    -DBUILD_EXAMPLES:BOOL=OFF -DBUILD_DOC:BOOL=OFF
  BUILD_COMMAND ${flexarm_cross_make}
  BUILD_BYPRODUCTS ${win64_libraries}/lib/libzip.a)

add_custom_target(flexarm_win64_libraries DEPENDS libxml2_win64 libzip_win64)
set(flexarm_win64_library_args
  -DFLEXARM_STATIC_LIBRARIES_DIR:PATH=${win64_libraries} -DZLIB_LIBRARY:FILEPATH=${win64_zlib})
