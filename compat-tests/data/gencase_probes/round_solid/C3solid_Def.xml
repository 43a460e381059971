<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef><constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/><gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/><speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
<mkconfig boundcount="240" fluidcount="9"/><geometry><definition dp="1"><pointmin x="-10" y="-10" z="-10"/><pointmax x="10" y="10" z="10"/></definition>
<commands><mainlist><setdrawmode mode="solid"/><setmkbound mk="0"/><drawcylinder radius="4"><point x="0" y="0" z="-3"/><point x="0" y="0" z="3"/></drawcylinder></mainlist></commands></geometry></casedef><execution><parameters/></execution></case>
