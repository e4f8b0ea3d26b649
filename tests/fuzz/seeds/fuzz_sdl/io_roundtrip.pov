#fopen F "data.txt" write
#write (F, "\"text\",", 5, ",", <1,2,3>, "\n")
#fclose F
#fopen F "data.txt" read
#read (F, S, N, V)
#while (defined(F)) #read (F, Q) #end
#include "data.txt"
#declare E = file_exists("data.txt") + file_exists("/etc/passwd");
sphere { V, N / 10 pigment { rgb E } }
