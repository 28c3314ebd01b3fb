<?xml version="1.0" encoding="US-ASCII"?>
<!DOCTYPE BIF [
  <!ELEMENT BIF ( NETWORK )*>
  <!ATTLIST BIF VERSION CDATA #REQUIRED>
]>
<!-- a small network in the layout of JavaBayes' examples -->
<BIF VERSION="0.3">
<NETWORK>
<NAME>Dog &amp; family</NAME>
<VARIABLE TYPE="nature">
  <NAME>family-out</NAME>
  <OUTCOME>true</OUTCOME>
  <OUTCOME>false</OUTCOME>
  <PROPERTY>position = (112, 69)</PROPERTY>
</VARIABLE>
<VARIABLE TYPE="nature">
  <NAME>light-on</NAME>
  <OUTCOME>true</OUTCOME>
  <OUTCOME>false</OUTCOME>
</VARIABLE>
<DEFINITION>
  <FOR>light-on</FOR>
  <GIVEN>family-out</GIVEN>
  <TABLE>0.6 0.4 <![CDATA[0.05]]> 0.95 </TABLE>
</DEFINITION>
<DEFINITION>
  <FOR>family-out</FOR>
  <TABLE>0.15 0.85</TABLE>
</DEFINITION>
</NETWORK>
</BIF>
