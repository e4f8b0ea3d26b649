// mirror_depth_5: the lecture's mirror-and-object depth series at max_trace_level 5
// (see mirror_depth.inc).
#declare Depth = 5;
#include "mirror_depth.inc"
