// mirror_depth_6: the lecture's mirror-and-object depth series at max_trace_level 6
// (see mirror_depth.inc).
#declare Depth = 6;
#include "mirror_depth.inc"
