/*
 * The lighting shadeops, written in SL. The compiler inlines them like user functions
 * (builtins.cpp flags them kPrelude); P and PI are the shading global and the constant.
 *
 * Lights are gathered with illuminance(P, N, PI/2), which never visits ambient lights.
 * __nondiffuse and __nonspecular may be uniform or varying in the light, so the flag is
 * read into a varying local, reset before each light (lightsource() leaves it alone
 * when the light has no such parameter).
 */

/* Sum of Cl over the ambient lights (those with no illuminate or solar). An illuminance
 * loop cannot see them, so the light loop provides the sum as an intrinsic. */
color ambient()
{
    return __ambientlights();
}

/* Lambert: Cl * (Ln . Nn) over the lights in the hemisphere of N. */
color diffuse(normal N)
{
    color C = 0;
    normal Nn = normalize(N);
    vector Ln;
    float nondiff;

    illuminance (P, Nn, PI/2) {
        nondiff = 0;
        lightsource("__nondiffuse", nondiff);
        if (nondiff == 0) {
            Ln = normalize(L);
            C += Cl * (Ln . Nn);
        }
    }
    return C;
}

/* One light's specular weight (RI 3.2): the half-angle lobe, L, N and V unit length. */
color specularbrdf(vector L; normal N; vector V; float roughness)
{
    vector H = normalize(L + V);
    return pow(max(0, N . H), 1 / roughness);
}

/* Blinn-style highlight: Cl * specularbrdf over the lights in the hemisphere of N. */
color specular(normal N; vector V; float roughness)
{
    color C = 0;
    normal Nn = normalize(N);
    vector Vn = normalize(V);
    float nonspec;

    illuminance (P, Nn, PI/2) {
        nonspec = 0;
        lightsource("__nonspecular", nonspec);
        if (nonspec == 0)
            C += Cl * specularbrdf(normalize(L), Nn, Vn, roughness);
    }
    return C;
}

/* Phong: the mirror direction of the viewer against each light, raised to size. */
color phong(normal N; vector V; float size)
{
    color C = 0;
    normal Nn = normalize(N);
    vector R = reflect(-normalize(V), Nn);
    float nonspec;

    illuminance (P, Nn, PI/2) {
        nonspec = 0;
        lightsource("__nonspecular", nonspec);
        if (nonspec == 0)
            C += Cl * pow(max(0, R . normalize(L)), size);
    }
    return C;
}

/* comp and setcomp of a point, vector or normal (PRMan, 3Delight): the index selects x, y
 * or z; as comp(color, i) does, the index is truncated and clamped to 0..2. */
float comp(point p; float i)
{
    return i >= 2 ? zcomp(p) : i >= 1 ? ycomp(p) : xcomp(p);
}

float comp(vector v; float i)
{
    return i >= 2 ? zcomp(v) : i >= 1 ? ycomp(v) : xcomp(v);
}

float comp(normal n; float i)
{
    return i >= 2 ? zcomp(n) : i >= 1 ? ycomp(n) : xcomp(n);
}

void setcomp(output point p; float i; float x)
{
    if (i >= 2) setzcomp(p, x);
    else if (i >= 1) setycomp(p, x);
    else setxcomp(p, x);
}

void setcomp(output vector v; float i; float x)
{
    if (i >= 2) setzcomp(v, x);
    else if (i >= 1) setycomp(v, x);
    else setxcomp(v, x);
}

void setcomp(output normal n; float i; float x)
{
    if (i >= 2) setzcomp(n, x);
    else if (i >= 1) setycomp(n, x);
    else setxcomp(n, x);
}

/* BMRT's (and 3Delight's) ray queries. A grid is shaded from the camera in a world with nothing to hit
 * (trace() is black, occlusion() 0): every point is at ray level 0, no ray is a shadow
 * ray, nothing occludes the path between two points, and a traced ray escapes. */
float raylevel()
{
    return 0;
}

float isshadowray()
{
    return 0;
}

float isindirectray()
{
    return 0;
}

color visibility(point from; point to)
{
    return 1;
}

/* Nothing is hit: the distance is beyond any scene (1e30, as fulltrace's), and the hit
 * point is where the ray left, the normal 0 (as fulltrace's). */
float rayhittest(point from; vector dir; output point Phit; output vector Nhit)
{
    Phit = from;
    Nhit = 0;
    return 1.0e30;
}

/* PRMan 13's shading normal: the normal itself turned toward the viewer, as for a two-sided
 * surface (RI's default Sides 2). */
normal shadingnormal(normal n)
{
    return faceforward(normalize(n), I, n);
}

/* BMRT's (and PRMan 11's) photon-map caustics: with nothing to focus light, none arrives. */
color caustic(point pos; normal Nn)
{
    return 0;
}

/* Returns 0, no hit: the hit distance is beyond any scene (1e30), and the ray leaves from
 * where it started, in its own direction. */
float fulltrace(point pos; vector dir; output color hitcolor; output float hitdist;
                output point Phit; output vector Nhit; output point Pmiss; output vector Rmiss)
{
    hitcolor = 0;
    hitdist = 1.0e30;
    Phit = pos;
    Nhit = 0;
    Pmiss = pos;
    Rmiss = dir;
    return 0;
}
