/* omnisolar: solar() with no arguments, light from every direction: L is exactly -R, the
 * surface's reflection direction negated. lightL exports that L for the surface to read
 * through lightsource(). */
light omnisolar(
    float intensity = 1;
    output varying vector lightL = 0)
{
    solar() {
        lightL = L;
        Cl = intensity;
    }
}
