// Ns, the lit surface's shading normal, and I are light globals (as in Aqsis's and PRMan 11's
// lights, Aqsis's envlight.sl, the SIGGRAPH 2001 softboxes.sl); Ns is not a surface's.
//! test check
light light_ns_global(float intensity = 1)
{
    normal Nf = faceforward(normalize(Ns), I);
    Cl = intensity * max(0, Nf . normalize(Ps));
}
surface no_ns_in_surface()
{
    Ci = color(Ns);
}

//! expect: "light_ns_global.sl", line 11: shader "no_ns_in_surface" - error: "Ns" is not a global variable of surface shaders
