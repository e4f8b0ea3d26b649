// mirror_depth_3: the lecture's mirror-and-object depth series at max_trace_level 3
// (see mirror_depth.inc).
#declare Depth = 3;
#include "mirror_depth.inc"
