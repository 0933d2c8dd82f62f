/* conesolar: a solar cone of width `angle` around `axis`: L is -R when -R lies in the cone,
 * else the cone's edge direction nearest to -R. lightL exports L for lightsource(). */
light conesolar(
    float intensity = 1;
    vector axis = vector (0, 0, 1);
    float angle = radians(20);
    output varying vector lightL = 0)
{
    solar(axis, angle) {
        lightL = L;
        Cl = intensity;
    }
}
