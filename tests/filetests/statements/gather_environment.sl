// gather's environment outputs (PRMan 13): a missed ray's "environment:color" and
// "environment:direction", looked up in "environmentmap". No ray direction is traced here,
// so like the hit outputs they keep their values in the else statement, which an
// image-based-lighting loop sums once per ray: 8 rays of (0.5, 0.25, 0) / 8 = (0.5, 0.25, 0).
// A type that does not fit an output is an error.
//! test run
//! grid: 3x2
//! at: 1,1 Ci = 0.5, 0.25, 0 tol 1e-6
surface gather_environment(string envmap = "sky.tex"; float samples = 8) {
    color hitc = 0, envc = color(0.5, 0.25, 0), sum = 0;
    vector envdir = vector(0, 0, 1);
    normal Nf = faceforward(normalize(N), I);
    gather ("illuminance", P, Nf, PI / 2, samples, "surface:Ci", hitc,
            "environment:color", envc, "environment:direction", envdir,
            "environmentmap", envmap, "environmentspace", "world") {
        sum += hitc;
    } else {
        sum += envc * zcomp(envdir);
    }
    Ci = sum / samples;
}
