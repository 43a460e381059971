<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef>
<constantsdef><lattice bound="1" fluid="1" /><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" /><gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" /><speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="9" />
<geometry><definition dp="0.1"><pointref x="0" y="0" z="0" /><pointmin x="0" y="0" z="0" /><pointmax x="2" y="2" z="1.3" /></definition>
<commands><mainlist>
<setshapemode>actual | bound</setshapemode><setdrawmode mode="full" />
<setdpctes ctespherenumsides="4" /><setdpctes ctecylindernumsides="8" /><dpctessave /><setdpctes ctespherenumsides="8" ctecylindernumsides="32" />
<setmkbound mk="0" /><drawsphere radius="0.37"><point x="0.5" y="0.5" z="0.5" /></drawsphere>
<setmkbound mk="1" /><drawcylinder radius="0.33"><point x="1.5" y="0.5" z="0.2" /><point x="1.5" y="0.5" z="1.1" /></drawcylinder>
<dpctesload />
<setmkbound mk="2" /><drawsphere radius="0.37"><point x="0.5" y="1.5" z="0.5" /></drawsphere>
<setmkbound mk="3" /><drawcylinder radius="0.33"><point x="1.5" y="1.5" z="0.2" /><point x="1.5" y="1.5" z="1.1" /></drawcylinder>
<shapeout file="" />
</mainlist></commands></geometry></casedef>
<execution><parameters><parameter key="TimeMax" value="1" /><parameter key="TimeOut" value="0.1" /></parameters></execution></case>