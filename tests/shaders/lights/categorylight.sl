/* categorylight: a point light that belongs to the light categories of __category
 * (comma-separated), for illuminance("category", ...) selection. */
light categorylight(
    float intensity = 1;
    point from = point (0, 0, 0);
    string __category = "key")
{
    illuminate(from) {
        Cl = intensity / (L . L);
    }
}
