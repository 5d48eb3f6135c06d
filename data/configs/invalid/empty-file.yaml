# expect: the file is empty
# Mistake: nothing but comments.
