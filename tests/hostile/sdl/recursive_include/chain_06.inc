#include "chain_07.inc"
