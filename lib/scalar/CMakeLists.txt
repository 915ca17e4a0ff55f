# The core's arithmetic type (STIFFIS_SCALAR: double or float), as a PUBLIC definition that every
# core library links and the installed package carries, and the archive that defines the link
# tag a mismatched consumer fails on.
stiffis_add_core_library(scalar
  src/link_tag.cpp
)
target_compile_definitions(stiffis_scalar PUBLIC STIFFIS_SCALAR=${STIFFIS_SCALAR})
