#pragma once
// One parser per `flexarm` command, after the command's name (cli.cpp dispatches to them).
#include "tools/master/cli.hpp"
#include "tools/master/cli_arguments.hpp"

namespace flexarm::master::cli_detail {

Command parseRun(ArgumentCursor& cursor);    // cli_run_sweep.cpp
Command parseSweep(ArgumentCursor& cursor);  // cli_run_sweep.cpp
Command parseInfo(ArgumentCursor& cursor);
Command parseCheck(ArgumentCursor& cursor);
Command parsePack(ArgumentCursor& cursor);

}  // namespace flexarm::master::cli_detail
