// PRMan 11's photonmap(), PRMan 13's subsurface() and shadingnormal(): the files the first two
// read are never found here, so they are black, as for a missing map; shadingnormal(N) is N
// turned toward the viewer (a two-sided surface, RI's default). At (1,1) N = (0, 0, -1)
// already faces the eye, so Oi = (0, 0, -1) and Ci = 0.5 + 0 + 0.
//! test run
//! grid: 3x2
//! vars: Ci,Oi
//! at: 1,1 Ci = 0.5, 0.5, 0.5
//! at: 1,1 Oi = 0, 0, -1 tol 1e-6
surface later_lookups(string photons = "caustics.pmap", cloud = "irradiance.ptc") {
    normal Nf = shadingnormal(-N);
    color indirect = photonmap(photons, P, Nf, "estimator", 50);
    color scattered = subsurface(P, Nf, "filename", cloud, "albedo", color(0.8, 0.6, 0.5));
    Ci = 0.5 + indirect + scattered;
    Oi = color(Nf);
}
