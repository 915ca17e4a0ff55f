#pragma once
// stiffis::cycle: the control cycle's computation (kernel -> fuzzy engine -> Result), the rule
// binding it consumes, and the latency histogram its drivers record into.

#include <stiffis/cycle/input_binding.h>
#include <stiffis/cycle/latency_histogram.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/cycle/stability_class.h>
