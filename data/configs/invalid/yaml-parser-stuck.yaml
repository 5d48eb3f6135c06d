# expect: yaml-parser-stuck.yaml:3:2: YAML syntax error: cannot be read from here on (',')
# Mistake: after an indented line, a line that starts with ',' (yaml-cpp's parser stopped reading there and the program ran out of memory).
 ,model: ../../models/scole.yaml
environment:
  type: space
