# Bad robot file, case "empty": nothing but comments.
#
