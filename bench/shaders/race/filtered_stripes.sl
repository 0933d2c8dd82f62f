/* Race workload 4: sine stripes antialiased with filterstep over their screen footprint. */
surface filtered_stripes(float freq = 20; color a = color(0.9, 0.9, 0.8), b = color(0.1, 0.2, 0.5))
{
    float x = sin(2 * PI * freq * s) * sin(2 * PI * freq * 0.5 * t);
    Ci = mix(a, b, filterstep(0, x));
    Oi = 1;
}
