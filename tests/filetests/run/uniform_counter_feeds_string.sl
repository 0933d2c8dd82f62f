// A counter declared uniform in a varying loop stays uniform when a string depends on it
// (strings are always uniform): it keeps counting the iterations of the points run together.
// Each lane's result is then the same within a run, so only the backends' agreement on
// which points run together matters: one block here (the grid is smaller than a vector).
//! test run
//! grid: 5x1
//! at: 0,0 Ci = 1, 1, 1
surface uniform_counter_feeds_string(string names[4] = {"a", "b", "c", "d"}) {
    uniform float i;
    for (i = 0; i < 3 && s > 0.5; i += 1) {
    }
    uniform string last = names[i];
    Ci = last == "d" ? 1 : 0;
}
