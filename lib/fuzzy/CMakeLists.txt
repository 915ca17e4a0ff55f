# The fuzzy inference engine: a read-only System, a per-instance Workspace, no heap, no OS calls.
stiffis_add_core_library(fuzzy
  src/name.cpp
  src/diagnostic.cpp
  src/system.cpp
  src/validate.cpp
  src/membership.cpp
  src/aggregate.cpp
  src/linear_envelope.cpp
  src/plan.cpp
  src/engine.cpp
  src/term_centroid.cpp
)
