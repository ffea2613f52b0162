// Index of the last sample with t[i] <= time (0 before the start).
export function frameAt(t, time) {
  let lo = 0, hi = t.length - 1;
  if (time >= t[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid] <= time) lo = mid; else hi = mid - 1;
  }
  return lo;
}
