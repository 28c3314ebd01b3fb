<?xml version="1.0"?>
<BIF VERSION="0.3">
<NETWORK>
<VARIABLE TYPE="nature"><NAME>a</NAME><OUTCOME>yes</OUTCOME>
</NETWORK>
</BIF>
