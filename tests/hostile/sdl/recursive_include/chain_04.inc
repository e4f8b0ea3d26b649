#include "chain_05.inc"
