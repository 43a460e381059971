<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:17">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="997" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="10" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="10" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.002" units_comment="metres (m)">
                <pointmin x="-0.009" y="-0.009" z="-0.017" />
                <pointmax x="0.809" y="0.109" z="0.601" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.0" y="0.0" z="0.0" />
                        <size x="0.2" y="0.1" z="0.4" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.2" y="0.0" z="0.0" />
                        <size x="0.008" y="0.1" z="0.5" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.008" y="-0.008" z="-0.016" />
                        <size x="0.816" y="0.116" z="0.016" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.596" y="0.0" z="-0.008" />
                        <size x="0.008" y="0.1" z="0.098" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.008" y="-0.008" z="-0.016" />
                        <size x="0.008" y="0.116" z="0.616" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.8" y="-0.008" z="-0.016" />
                        <size x="0.008" y="0.116" z="0.616" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.008" y="-0.008" z="-0.016" />
                        <size x="0.816" y="0.008" z="0.616" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.008" y="0.1" z="-0.016" />
                        <size x="0.816" y="0.008" z="0.616" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0.0" finish="0.12" />
                <mvfile id="1" duration="0.12">
                    <file name="DambreakGateTimeSeries.csv" fields="2" fieldtime="0" fieldz="1" />
                </mvfile>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <flexstrucs>
                <flexstrucbody mkbound="2" mkclamp="1">
                    <density value="1161.54" comment="Mass density" units_comment="kg/m^3" />
                    <youngmod value="8.75e5" comment="Young Modulus" units_comment="Pa" />
                    <poissratio value="0.49" comment="Poisson ratio" />
                    <constitmodel value="3" comment="Constitutive model 1:Plane Strain (2D), 2:Plane Stress (2D), 3:St. Venant Kirchhoff (3D)" />
                    <hgfactor value="0.1" comment="Hourglass correction factor: keep as low as possible (default=0)" />
                </flexstrucbody>
            </flexstrucs>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="1" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="2" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="8.92678034e-7" comment="Viscosity value" />
            <parameter key="DensityDT" value="1" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="CoefDtMin" value="0.001" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtAllParticles" value="1" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="1.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.005" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
        <particles np="2503102" nb="1532902" nbf="1459402" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.009" y="-0.009" z="-0.015" />
                    <posmax x="0.807" y="0.105" z="0.599" />
                </positions>
                <fixed count="1459402" id="0-1459401" mkcount="2" mkvalues="11,13" />
                <moving count="73500" id="1459402-1532901" mkcount="2" mkvalues="10,12" />
                <fluid count="970200" id="1532902-2503101" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="1" mk="11" begin="0" count="174734" />
            <fixed mkbound="3" mk="13" begin="174734" count="1284668" />
            <moving mkbound="0" mk="10" begin="1459402" count="61250" refmotion="0" />
            <moving mkbound="2" mk="12" begin="1520652" count="12250" refmotion="1" />
            <fluid mkfluid="0" mk="1" begin="1532902" count="970200" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.1" />
            <gamma value="7" />
            <rhop0 value="997" units_comment="kg/m^3" />
            <dp value="0.002" units_comment="metres (m)" />
            <h value="0.0034641016151" units_comment="metres (m)" />
            <b value="1424285.7143" units_comment="Pascal (Pa)" />
            <massbound value="0.000007976" units_comment="kg" />
            <massfluid value="0.000007976" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="0.12" />
                <mvrectfile id="1" duration="0.12">
                    <file name="DambreakGateTimeSeries.csv" fields="2" fieldtime="0" fieldz="1" />
                </mvrectfile>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseDambreak3D_FSI__Actual.vtk" mk="10-13" mkbound="0-3" />
        </vtkout>
    </execution>
</case>
