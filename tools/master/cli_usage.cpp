// The help texts of `flexarm` and of each of its commands (declared in cli.hpp).
#include "tools/master/cli.hpp"

namespace flexarm::master {

const std::string& mainUsage() {
  static const std::string text =
      "usage: flexarm <command> [arguments]\n"
      "  The flexarm co-simulation master: runs systems of FMI 2.0 co-simulation FMUs described\n"
      "  by SSP 1.0 system structure files (.ssd) or packages (.ssp).\n"
      "commands:\n"
      "  run SYSTEM.ssd [options]   run a system and write its results as CSV\n"
      "  sweep SYSTEM.ssd [options] run a study: many cases of a system, a CSV row per case\n"
      "  pack SYSTEM.ssd [-o F.ssp] write the system and its FMUs and .ssv files as one .ssp\n"
      "  report [--out DIR]         the model beside the seeds' figures: an HTML page of figures\n"
      "  info FMU                   describe an FMU: model, capabilities, variables\n"
      "  check FMU [options]        check an FMI 2.0 FMU against the standard\n"
      "  help [COMMAND]             this text, or the help of a command\n"
      "options:\n"
      "  --help, -h                 this text\n"
      "  --version                  the program's version and the commit it was built from\n"
      "Each command takes --help. Exit status 0 on success, 1 on error (one line on stderr),\n"
      "130 when a run is interrupted with Ctrl-C; 'check' exits with 1 when it finds an error.\n";
  return text;
}

const std::string& runUsage() {
  static const std::string text =
      "usage: flexarm run SYSTEM.ssd [options]\n"
      "       flexarm run SYSTEM.ssp [options]\n"
      "  Runs the system at fixed communication steps t_k = t0 + k h and writes a CSV with a\n"
      "  row per output interval: time, then component.variable columns (SI values). An .ssp\n"
      "  package (see 'flexarm pack') is unpacked into a temporary folder and its\n"
      "  SystemStructure.ssd run.\n"
      "options:\n"
      "  --start S                  start time (default: the .ssd's DefaultExperiment, else 0)\n"
      "  --stop S                   stop time (default: the .ssd's DefaultExperiment, else 1)\n"
      "  --step H                   base communication step (default: the .ssd's flexarm\n"
      "                             annotation, else 1e-3)\n"
      "  --algorithm A              gauss-seidel or jacobi (default: the .ssd's flexarm\n"
      "                             annotation, else gauss-seidel)\n"
      "  --parameters FILE.ssv      set the values of an SSP parameter set whose names are\n"
      "                             C.V, after the .ssd's bindings (repeatable, in order)\n"
      "  --set C.V=X                set parameter or unconnected input V of component C to X\n"
      "                             after the bindings and --parameters (repeatable)\n"
      "  --step-multiple C=M        component C steps every M base steps (repeatable)\n"
      "  --output FILE, -o FILE     the CSV file (default: SYSTEM.csv in this folder)\n"
      "  --record LIST              the variables to record, as C.V,C.V,... (default: every\n"
      "                             connected variable and every output)\n"
      "  --output-interval S        a row every S seconds, a multiple of the step (default: H)\n"
      "  --no-output                write no CSV (the summary and the move's figures remain)\n"
      "  --tolerance T              relative tolerance handed to the FMUs' solvers\n"
      "  --no-loop-solving          refuse algebraic loops instead of solving them\n"
      "  --verbose, -v              print the plan (orders, loops, steps) and the FMUs' messages\n"
      "  --quiet, -q                no progress bar, no summary\n"
      "  --help, -h                 this text\n";
  return text;
}

const std::string& infoUsage() {
  static const std::string text =
      "usage: flexarm info FMU\n"
      "  Prints what to know before importing an FMI 2.0 co-simulation FMU: model name, FMI\n"
      "  version, GUID, generation tool, capability flags, default experiment and a table of\n"
      "  its variables (name, type, causality, variability, start, unit, description).\n"
      "options:\n"
      "  --help, -h                 this text\n";
  return text;
}

const std::string& checkUsage() {
  static const std::string text =
      "usage: flexarm check FMU [options]\n"
      "  Checks any FMI 2.0 FMU (co-simulation, Model Exchange or both) against the standard and\n"
      "  prints every finding as\n"
      "  'severity [rule, FMI 2.0 section] location: message', then a summary line; an FMI 3.0\n"
      "  FMU goes through the same stages with the FMI 3.0 rules (its 3.0 XSD, platform tuples,\n"
      "  the 75 functions of fmi3Functions.h, its co-simulation interface driven):\n"
      "  archive      entry names, links, modelDescription.xml, binaries/linux64/<id>.so (2.3)\n"
      "  platforms    every binaries/<platform>/ folder: a known platform (win64, linux64,\n"
      "               aarch64-linux, ...) with its <id>.dll/.so present and an ELF or PE header\n"
      "               for its machine; the host's own binary is loaded by the next stages\n"
      "  description  fmiVersion, XML schema, the semantic rules of section 2.2\n"
      "  binary       it loads and exports every function of its interfaces; version \"2.0\",\n"
      "               platform \"default\"\n"
      "  runtime      wrong GUID refused, instance name copied, the calling sequence over the\n"
      "               default experiment in two drives (the master's: set, read, step; the\n"
      "               after-step drive of FMPy and fmusim: set, step, read), reading changes\n"
      "               nothing the FMU computes, Discard through the status getters, FMU-state\n"
      "               round trip, forbidden calls (2.1, 4.2); a Model Exchange FMU is run by the\n"
      "               checker's CVODE with its events (3.2); every call into the FMU runs in a\n"
      "               child process, so a crash or a hang is a finding\n"
      "  comparison   with --reference: the FMI cross-check rule (FMPy's validate_result), for\n"
      "               every drive\n"
      "An error breaks a \"must\" of the standard; a warning is allowed by the standard but\n"
      "worth knowing (each message says why it is only a warning).\n"
      "options:\n"
      "  --schema DIR               folder with fmi2ModelDescription.xsd; without it the first\n"
      "                             of FLEXARM_FMI2_SCHEMA_DIR (environment), the build's folder,\n"
      "                             <prefix>/share/flexarm/fmi2-schema next to the program,\n"
      "                             /usr/local/share/flexarm/fmi2-schema and\n"
      "                             /usr/share/flexarm/fmi2-schema that holds it (the report's\n"
      "                             first line names it; without any, no XSD validation)\n"
      "  --fmi3-schema DIR          folder with fmi3ModelDescription.xsd, for FMI 3.0 FMUs; without\n"
      "                             it the same search (FLEXARM_FMI3_SCHEMA_DIR, the build's,\n"
      "                             .../share/flexarm/fmi3-schema)\n"
      "  --strict                   warnings count as errors (exit status 1)\n"
      "  --reference REF.csv        compare the run with this <Model>_ref.csv\n"
      "  --input IN.csv             input signals (default: <Model>_in.csv next to the reference;\n"
      "                             without one, inputs keep their start values)\n"
      "  --options REF.opt          StartTime, StopTime, StepSize, RelTol of the run (default:\n"
      "                             <Model>_ref.opt next to the reference, else the\n"
      "                             DefaultExperiment)\n"
      "  --tolerance F              band half-width as a fraction of the reference's range\n"
      "                             (default 0.1)\n"
      "  --max-outside F            a variable fails with this fraction of its samples outside the\n"
      "                             band (default 0.1)\n"
      "  --timeout S                seconds a call into the FMU may take before it counts as\n"
      "                             hanging (default 60)\n"
      "  --probe-timeout S          the same for the forbidden calls of the probes (default 5)\n"
      "  --budget S                 seconds the whole check may take; what has not run by then\n"
      "                             is named and not checked (default 600)\n"
      "  --help, -h                 this text\n"
      "Exit status 0 when no finding is an error (with --strict: no error and no warning),\n"
      "1 otherwise.\n";
  return text;
}

const std::string& sweepUsage() {
  static const std::string text =
      "usage: flexarm sweep SYSTEM.ssd [options]\n"
      "       flexarm sweep --merge OUT.csv SHARD.csv...\n"
      "  Runs a study: one case of the system per set of parameter values, and writes one CSV row\n"
      "  per case (index, the case's values, its metrics, its status and, if it failed, why), in\n"
      "  case order. A failed case is a row, never the end of the study.\n"
      "cases (combined as a product):\n"
      "  --vary C.V=A:STEP:B        A, A+STEP, ..., B (repeatable; the grid is the product)\n"
      "  --vary C.V=V1,V2,...       these values\n"
      "  --sample C.V=DIST          uniform(a,b), normal(m,s) or lognormal(m,s) (repeatable)\n"
      "  --cases N --seed S         N Monte Carlo draws; a case's draw depends only on S and its index\n"
      "  --cases-file FILE.csv      one row per case, a column per C.V\n"
      "results:\n"
      "  --metric [NAME=]EXPR       final(C.V), min(C.V), max(C.V), mean(C.V,T0,T1), ptp(C.V),\n"
      "                             value(C.V) (a parameter or calculated parameter after\n"
      "                             initialisation), or a move metric of the system: rise,\n"
      "                             settling, overshoot, finalError, residualVibration, peakTorque,\n"
      "                             controlEnergy (repeatable; default: the move metrics, else\n"
      "                             the final value of every output; with --no-simulation every\n"
      "                             calculated parameter)\n"
      "  --no-simulation            instantiate, initialise and read the metrics: no steps\n"
      "  --output FILE, -o FILE     the study's CSV (default: SYSTEM_sweep.csv in this folder)\n"
      "  --per-case-results DIR     also each case's time series, DIR/case_<index>.csv\n"
      "  --resume                   continue the study in FILE: run only the cases it lacks\n"
      "workers:\n"
      "  --jobs N, -j N, -jN        N worker threads (default: the number of cores)\n"
      "  --isolate                  workers are processes: a case that crashes or hangs its worker\n"
      "                             is a failed row, and the worker is replaced (FMUs that can\n"
      "                             be instantiated only once per process always run so)\n"
      "  --case-timeout S           with --isolate: a case running longer fails\n"
      "  --shard I/N                run slice I (0 <= I < N) of the study's cases (cluster job arrays)\n"
      "  --merge OUT.csv SHARD...   join the shards of one study into the file one run writes\n"
      "and every option of 'flexarm run' but --output (see 'flexarm run --help'). Under mpirun,\n"
      "a build with FLEXARM_WITH_MPI spreads the cases over the ranks; rank 0 writes the CSV.\n";
  return text;
}

const std::string& packUsage() {
  static const std::string text =
      "usage: flexarm pack SYSTEM.ssd [-o SYSTEM.ssp]\n"
      "  Writes the system as one SSP 1.0 package (a zip): SystemStructure.ssd, the .ssd with\n"
      "  every component source rewritten to resources/<file name> and every parameter binding's\n"
      "  .ssv source likewise, then the FMUs and .ssv files under resources/ (clashing names get\n"
      "  _2, _3, ...). Everything else of the .ssd is kept. The same inputs give the same bytes.\n"
      "  'flexarm run SYSTEM.ssp' runs it.\n"
      "options:\n"
      "  --output FILE, -o FILE     the package, named *.ssp (default: SYSTEM.ssp in this\n"
      "                             folder); never one of the files it packs\n"
      "  --help, -h                 this text\n";
  return text;
}

}  // namespace flexarm::master
