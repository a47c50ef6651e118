<?xml version="1.0" encoding="ISO-8859-1"?>
<!DOCTYPE robot [<!ENTITY x "&#x10FFFF;&#0;">]>
<robot name="ÿþ&x;&amp;&lt;"><link name="&#65;"/><joint name="&#104;inge" type="revolute"><parent link="A"/><child link="A"/><limit lower="0" upper="1"/></joint>
<![CDATA[ ]]></robot