/* random_sites: random() at three call sites, one of them in a loop, so the golden pins the
 * hash of (seed, point index, call site, count) over the grid (SPEC.md "random()"): every
 * backend and lane width must give these numbers. */
surface random_sites(output varying float first = 0; output varying color triple = 0;
                     output varying float looped = 0)
{
    float i;
    first = random();
    triple = color random();
    for (i = 0; i < 3; i += 1)
        looped += random() / 3;
    Ci = color (first, looped, comp(triple, 2));
    Oi = Os;
}
