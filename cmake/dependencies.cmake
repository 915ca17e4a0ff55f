# The external packages stiffis's libraries link, in one place: how each is found here and how
# the installed package finds it again (cmake/install.cmake turns every imported target a
# component links into a find_dependency() with these arguments).

# Eigen 3.4: the fixed-size matrices of kinematics and stiffness (header-only). Found by each
# directory whose targets use it, so a build of fuzzy alone never looks for it.
set(STIFFIS_EIGEN_FIND_ARGS 3.4 NO_MODULE)
macro(stiffis_find_eigen)
  find_package(Eigen3 ${STIFFIS_EIGEN_FIND_ARGS} REQUIRED)
endmacro()

# Imported-target namespace -> find_package arguments, for the installed stiffisConfig.cmake.
# A component that links an imported target of a namespace not listed here stops the configure
# (install.cmake), so a new dependency cannot ship a package that fails to load.
set(STIFFIS_PACKAGE_FOR_Eigen3 Eigen3 ${STIFFIS_EIGEN_FIND_ARGS})
set(STIFFIS_PACKAGE_FOR_Threads Threads)
