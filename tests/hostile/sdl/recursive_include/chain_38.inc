#include "chain_39.inc"
