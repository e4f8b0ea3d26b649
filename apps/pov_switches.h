// POV-Ray's command-line switches (+W640 +H480 +A0.3 -J +Iscene.pov …),
// translated into `lucent render` options, so that `lucent` can stand in for
// `povray` on the command line.
#pragma once

#include "apps/commands.h"

namespace lucent::cli {

// True when the arguments look like a povray invocation rather than a Lucent
// subcommand: a first argument that is a .pov file, a +/- switch or Declare=.
bool looks_like_pov_invocation(const Args& args);

// The `lucent render` arguments for a povray-style invocation. Throws
// UsageError (apps/option_parser.h) on a switch it does not know.
Args translate_pov_switches(const Args& args);

}  // namespace lucent::cli
