#fopen F "../lucent-fuzz-escape.txt" write
#write (F, "escaped\n")
#fclose F
