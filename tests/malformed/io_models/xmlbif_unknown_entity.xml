<?xml version="1.0"?>
<BIF VERSION="0.3">
<NETWORK>
<VARIABLE TYPE="nature"><NAME>a &nbsp; b</NAME><OUTCOME>yes</OUTCOME></VARIABLE>
</NETWORK>
</BIF>
