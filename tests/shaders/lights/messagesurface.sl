/* messagesurface: reads the other shaders of its group. Ci = (the atmosphere's tint, red
 * channel, or -1), (the displacement's height, or -1), (Σ of surfacereader lights' distance
 * outputs, via lightsource()). Oi's red is 1 when a light's seenKd equals this Kd. */
surface messagesurface(float Kd = 0.75; output varying float lightsum = 0)
{
    color tint = -1;
    float height = -1;
    float seen = 0, d, kd;
    atmosphere("tint", tint);
    displacement("height", height);
    illuminance(P) {
        d = 0;
        if (lightsource("distance", d) != 0)
            lightsum += d;
        kd = -1;
        lightsource("seenKd", kd);
        if (kd == Kd)
            seen = 1;
    }
    Ci = color (comp(tint, 0), height, lightsum);
    Oi = color (seen, 0, 0);
}
