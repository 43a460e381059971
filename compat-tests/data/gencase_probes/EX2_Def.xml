<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef><constantsdef><gravity x="0" y="0" z="-9.81"/><rhop0 value="1000"/><hswl value="0" auto="true"/><gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/><speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
<mkconfig boundcount="240" fluidcount="9"/><geometry><definition dp="0.1"><pointmin x="-1" y="0" z="-1"/><pointmax x="4" y="0" z="2"/></definition>
<commands><mainlist><setdrawmode mode="full"/><setmkbound mk="0"/>
<drawextrude closed="false"><point x="0" y="0" z="1"/><point x="0" y="0" z="0"/><point x="1.2" y="0" z="0"/><point x="1.55" y="0" z="0.4"/><point x="1.9" y="0" z="0"/><point x="3" y="0" z="0"/><point x="3" y="0" z="1"/><extrude x="0" y="0.1" z="0"/><layers vdp="0,1,2"/></drawextrude>
<setmkfluid mk="0"/><fillbox x="0.5" y="0" z="0.5"><modefill>void</modefill><point x="-0.1" y="-1" z="-0.1"/><size x="3.2" y="2" z="0.8"/></fillbox>
</mainlist></commands></geometry></casedef><execution><parameters/></execution></case>
