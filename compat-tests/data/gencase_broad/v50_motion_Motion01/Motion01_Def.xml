<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.053 (24-10-2017)" date="07-11-2017 14:19:57">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.01">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="2" y="1" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <move x="0" y="0.03" z="0.02" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.05" y="0.04" z="0.02" />
                    </drawbox>
                    <move x="0" y="-0.03" z="-0.02" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1.85" y="0.1" z="0.02" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" finish="5.4" />
                <mvrect id="1" duration="0.6" next="2">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="2" duration="0.3" next="3" />
                <mvrect id="3" duration="0.6" next="4">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="4" duration="0.3" next="5" />
                <mvrect id="5" duration="0.6" next="6">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="6" duration="0.3" next="7" />
                <mvrect id="7" duration="-1" next="1">
                    <vel x="-1.8" y="0" z="0" units_comment="m/s" />
                </mvrect>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="6" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
        </parameters>
        <particles np="4530" nb="4530" nbf="4482" mkboundfirst="11" mkfluidfirst="1">
            <_summary>
                <fixed count="4482" id="0-4481" mkcount="1" mkvalues="11" />
                <moving count="48" id="4482-4529" mkcount="1" mkvalues="12" />
            </_summary>
            <fixed mkbound="0" mk="11" begin="0" count="4482" />
            <moving mkbound="1" mk="12" begin="4482" count="48" refmotion="0" />
        </particles>
        <constants>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="1.7320508076E-002" units_comment="metres (m)" />
            <b value="0.0000000000E+000" units_comment="Pascal (Pa)" />
            <massbound value="1.0000000000E-003" units_comment="kg" />
            <massfluid value="1.0000000000E-003" units_comment="kg" />
        </constants>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="5.4" />
                <mvrect id="1" duration="0.6" next="2">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="2" duration="0.3" next="3" />
                <mvrect id="3" duration="0.6" next="4">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="4" duration="0.3" next="5" />
                <mvrect id="5" duration="0.6" next="6">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <wait id="6" duration="0.3" next="7" />
                <mvrect id="7" duration="-1" next="1">
                    <vel x="-1.8" y="0" z="0" units_comment="m/s" />
                </mvrect>
            </objreal>
        </motion>
    </execution>
</case>
