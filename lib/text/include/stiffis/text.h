#pragma once
// stiffis::text: the core's text for people and files, the part that formats floating-point
// numbers. One include for the whole module; each header below states its contract.

#include <stiffis/text/bind_error.h>         // format_bind_error
#include <stiffis/text/diagnostic.h>         // render_numbers, format_diagnostic
#include <stiffis/text/number.h>             // format_scalar, format_number
#include <stiffis/text/robot_file_writer.h>  // write_robot_file
#include <stiffis/text/rule_writer.h>        // write_fcl, write_fis, write
