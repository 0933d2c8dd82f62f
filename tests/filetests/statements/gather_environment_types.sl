// gather's "environment:color" is a color and "environment:direction" a vector: another
// type is an error that says which.
//! test check
surface gather_environment_types() {
    float envc = 0;
    color envdir = 0;
    gather ("illuminance", P, N, PI / 2, 4, "environment:color", envc,
            "environment:direction", envdir) {
    } else {
        Ci += envc;
    }
}

//! expect: "gather_environment_types.sl", line 7: shader "gather_environment_types" - error: gather output "environment:color" is color, not float
//! expect: "gather_environment_types.sl", line 8: shader "gather_environment_types" - error: gather output "environment:direction" is vector, not color
