// mirror_depth_2: the lecture's mirror-and-object depth series at max_trace_level 2
// (see mirror_depth.inc).
#declare Depth = 2;
#include "mirror_depth.inc"
