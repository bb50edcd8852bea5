# The Debian side of Fourveo: the package list covers the build (label packages), and the .deb
# packages build, hold what they must, and pass lintian (label package).
# The check runs through its #!/usr/bin/env python3 line, not a Python that configure found:
# the build itself needs no Python, so configure does not look for one.
find_program(FOURVEO_DPKG_QUERY dpkg-query)
if(FOURVEO_DPKG_QUERY AND CMAKE_GENERATOR STREQUAL "Ninja")
    # Everything this build read from outside the checkout comes from a package that
    # deps/debian-packages.txt reaches through Depends, and every listed package is needed.
    add_test(NAME debian_package_list_covers_the_build
        COMMAND ${PROJECT_SOURCE_DIR}/tools/check-debian-packages.py
            --build ${CMAKE_BINARY_DIR} --source ${PROJECT_SOURCE_DIR})
    # The same check with libqt6opengl6-dev left out of the list fails and names it (the
    # package a bare Debian 12 once lacked).
    add_test(NAME debian_package_check_names_a_missing_package
        COMMAND ${CMAKE_COMMAND}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DLEFT_OUT=libqt6opengl6-dev
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_names_missing_package.cmake)
    set_tests_properties(debian_package_list_covers_the_build
        debian_package_check_names_a_missing_package PROPERTIES LABELS packages TIMEOUT 120
        # They read build.ninja and Ninja's logs, which CPack's build in debian_package writes.
        RESOURCE_LOCK fourveo_ninja_logs)
endif()

find_program(FOURVEO_LINTIAN lintian)
find_program(FOURVEO_DPKG_DEB dpkg-deb)
if(FOURVEO_DPKG_DEB)
    # Builds fourveo_<version>_amd64.deb and fourveo-dev_<version>_amd64.deb with CPack, checks
    # their file lists and Depends, runs the unpacked programs, and runs lintian.
    add_test(NAME debian_package
        COMMAND ${CMAKE_COMMAND}
            -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DVERSION=${PROJECT_VERSION}
            -DCPACK=${CMAKE_CPACK_COMMAND}
            -DLINTIAN=${FOURVEO_LINTIAN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_and_check_deb.cmake)
    set_tests_properties(debian_package PROPERTIES
        LABELS package
        TIMEOUT 900
        RESOURCE_LOCK fourveo_ninja_logs
        # The unpacked programs must find their own plugins, not the build tree's.
        ENVIRONMENT "FOURVEO_PLUGIN_PATH=;LC_ALL=C;QT_QPA_PLATFORM=offscreen")
endif()
