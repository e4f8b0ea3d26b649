#fopen F "../../../../../../etc/passwd" read
#read (F, X)
