/* surfacereader: a point light whose colour is the surface's Kd, read by message passing
 * (surface("Kd", ...)); 0.25 when the surface has no Kd. It exports what it read in seenKd
 * and its distance to each point in distance (output varying), for lightsource(). */
light surfacereader(
    point from = point (0, 0, 0);
    output float seenKd = -1;
    output varying float distance = 0)
{
    uniform float kd = 0.25;
    surface("Kd", kd);
    seenKd = kd;
    illuminate(from) {
        distance = length(L);
        Cl = kd;
    }
}
