<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef><constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/><gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/><speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
<mkconfig boundcount="240" fluidcount="9"/><geometry><definition dp="0.1"><pointmin x="-1" y="0" z="-1"/><pointmax x="3" y="0" z="3"/></definition>
<commands><mainlist><setdrawmode mode="full"/><setboxlimitmode mode="full"/><setmkfluid mk="0"/><fillbox x="0.5" y="0" z="0.5"><modefill>void</modefill><point x="-0.04" y="-1" z="-0.04"/><size x="1.08" y="2" z="1.08"/></fillbox></mainlist></commands></geometry></casedef><execution><parameters/></execution></case>
