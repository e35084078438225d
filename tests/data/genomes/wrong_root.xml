<?xml version="1.0" encoding="UTF-8"?>
<html>
  <body>not a genome</body>
</html>
