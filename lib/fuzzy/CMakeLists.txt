# The fuzzy inference engine: a read-only System, a per-instance Workspace, no heap, no OS calls.
stiffis_add_core_library(stiffis_fuzzy
  name.cpp
  diagnostic.cpp
  system.cpp
  validate.cpp
  membership.cpp
  aggregate.cpp
  linear_envelope.cpp
  engine.cpp
  term_centroid.cpp
)
