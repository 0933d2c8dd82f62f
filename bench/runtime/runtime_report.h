// The runtime report (`sljit --bench --runtime`, `sljit_runtime_report`): for every kernel,
// target and precision tier, the error against runtime/ref's double instantiation and the
// time per lane, beside the scalar float reference.
#pragma once

namespace sljit::bench {

// Options: --json (JSON instead of the table), --plot FILE.png, --points N (error sample,
// default 65536), --repetitions R (timing, default 7), --filter TEXT (cases whose name
// contains TEXT). Returns the process exit status: 0, or 2 for bad usage.
int runtime_report(int argc, char** argv);

} // namespace sljit::bench
