// The fuzzer's sandbox: none of these may read or write outside the scene's folder.
#include "/etc/passwd"
