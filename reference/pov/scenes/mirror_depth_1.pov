// mirror_depth_1: the lecture's mirror-and-object depth series at max_trace_level 1
// (see mirror_depth.inc).
#declare Depth = 1;
#include "mirror_depth.inc"
