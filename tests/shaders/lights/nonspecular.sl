/* nonspecular: a distant light that specular() and phong() ignore (a uniform __nonspecular,
 * as the seed's "float __nonspecular = 1"); diffuse() still sees it. */
light nonspecular(
    float intensity = 1;
    vector direction = vector (0, 0, 1);
    float __nonspecular = 1)
{
    solar(direction, 0) {
        Cl = intensity;
    }
}
